// Splits a motion's amount into constant + sum of coefficient·q: how each joint drives the motion.
#pragma once

#include "kingen/model/model.hpp"

#include <unordered_map>
#include <utility>
#include <vector>

namespace kingen::model {

struct AffineForm {
    GiNaC::ex constant;                              // the amount at q = 0 (may contain parameters)
    std::vector<std::pair<int, GiNaC::ex>> terms;    // (joint index, coefficient), in joint order
    int nonaffine_joint = -1;                        // a joint that enters other than k·q, or -1
};

// The joints' symbols by index, so that finding the joints in an expression costs its size, not the dof.
class JointSymbols {
public:
    explicit JointSymbols(const std::vector<Joint>& joints);
    explicit JointSymbols(std::vector<GiNaC::symbol> joints);
    // Indices of the joints whose symbols occur in `e`, ascending.
    std::vector<int> in(const GiNaC::ex& e) const;
    const GiNaC::symbol& symbol(int joint) const { return symbols_[joint]; }

private:
    std::vector<GiNaC::symbol> symbols_;
    std::unordered_map<unsigned, int> index_;  // symbolic::serial -> joint: built for every kernel, so cheaply
};

AffineForm affine_form(const GiNaC::ex& amount, const JointSymbols& joints);
AffineForm affine_form(const GiNaC::ex& amount, const std::vector<Joint>& joints);

}  // namespace kingen::model
