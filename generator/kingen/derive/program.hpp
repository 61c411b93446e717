// A straight-line program: temporaries defined one by one from joints, parameters and earlier temporaries.
#pragma once

#include "kingen/derive/sink.hpp"
#include "kingen/model/affine.hpp"
#include "kingen/ir/step.hpp"
#include "kingen/symbolic/stable_order.hpp"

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

    model::JointSymbols joints_;
    std::vector<ir::Step> steps_;
    std::map<GiNaC::ex, GiNaC::ex, symbolic::KeyLess> values_;                          // rhs -> temporary
    std::map<GiNaC::ex, std::pair<GiNaC::ex, GiNaC::ex>, symbolic::KeyLess> trig_;       // base -> (cos, sin)
    int count_ = 0;
};

}  // namespace kingen::derive
