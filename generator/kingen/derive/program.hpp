// A straight-line program: temporaries defined one by one from joints, parameters and earlier temporaries.
#pragma once

#include "kingen/derive/sink.hpp"
#include "kingen/model/affine.hpp"
#include "kingen/ir/step.hpp"

#include <map>
#include <string>
#include <vector>

namespace kingen::derive {

// The sink that emits code: one temporary per non-trivial value, identical values computed once.
class Program : public Sink {
public:
    explicit Program(std::vector<GiNaC::symbol> joints) : joints_(std::move(joints)) {}

    GiNaC::ex bind(const GiNaC::ex& value) override;
    std::pair<GiNaC::ex, GiNaC::ex> cos_sin(const GiNaC::ex& angle) override;

    const std::vector<ir::Step>& steps() const { return steps_; }

private:
    GiNaC::symbol fresh(const std::string& prefix);

    // GiNaC's order with ties of hash broken by structure (symbolic::stable_compare): ex_is_less alone takes two
    // relationals of one operator whose hashes tie (x >= c x does for every x) for equal, so that one flag could
    // stand for another, as the map's shape (hashes, which change from run to run) has it.
    struct Less {
        bool operator()(const GiNaC::ex& a, const GiNaC::ex& b) const;
    };

    model::JointSymbols joints_;
    std::vector<ir::Step> steps_;
    std::map<GiNaC::ex, GiNaC::ex, Less> values_;                                          // rhs -> temporary
    std::map<GiNaC::ex, std::pair<GiNaC::ex, GiNaC::ex>, GiNaC::ex_is_less> trig_;          // base -> (cos, sin)
    int count_ = 0;
};

}  // namespace kingen::derive
