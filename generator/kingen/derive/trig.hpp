// Cosine and sine of an affine angle with exact quarter turns and the sign taken out, so that
// cos(phi2 - pi/2) becomes sin(phi2) and shares one evaluation with every other use of phi2.
#pragma once

#include "kingen/model/affine.hpp"

#include <ginac/ginac.h>

#include <utility>
#include <vector>

namespace kingen::derive {

// angle = sign·base + quarter·pi/2, with base either 0 or non-constant and its leading joint coefficient positive.
struct SplitAngle {
    GiNaC::ex base;
    int sign = 1;     // +1 or -1
    int quarter = 0;  // 0..3
};

// `joints` orders the variables for the sign convention (first joint present gets a positive coefficient).
SplitAngle split_angle(const GiNaC::ex& angle, const model::JointSymbols& joints);
SplitAngle split_angle(const GiNaC::ex& angle, const std::vector<GiNaC::symbol>& joints);

// (cos angle, sin angle) from (cos base, sin base).
std::pair<GiNaC::ex, GiNaC::ex> rotate(const SplitAngle& split, const GiNaC::ex& cos_base, const GiNaC::ex& sin_base);

// (cos angle, sin angle) as closed-form GiNaC functions of the reduced angle.
std::pair<GiNaC::ex, GiNaC::ex> cos_sin(const GiNaC::ex& angle, const std::vector<GiNaC::symbol>& joints);

}  // namespace kingen::derive
