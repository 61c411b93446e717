// Splits a motion's amount into constant + sum of coefficient·q: how each joint drives the motion.
#pragma once

#include "kingen/model/model.hpp"

#include <utility>
#include <vector>

namespace kingen::model {

struct AffineForm {
    GiNaC::ex constant;                              // the amount at q = 0 (may contain parameters)
    std::vector<std::pair<int, GiNaC::ex>> terms;    // (joint index, coefficient), in joint order
    int nonaffine_joint = -1;                        // a joint that enters other than k·q, or -1
};

AffineForm affine_form(const GiNaC::ex& amount, const std::vector<Joint>& joints);

}  // namespace kingen::model
