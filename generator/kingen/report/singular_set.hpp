// The singular set of a Jacobian from its determinant: the factors that depend on the joints, each of which
// vanishes on a part of the set (l1*l2*sin(phi2): sin(phi2) = 0).
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace kingen::report {

// The determinant split into its factors that hold a joint: a product's factors, and of a sum the factors every
// term shares followed by the sum of what remains. Empty when the determinant holds no joint (never singular
// unless it is 0).
std::vector<GiNaC::ex> singular_factors(const GiNaC::ex& determinant, const std::vector<GiNaC::symbol>& joints);

}  // namespace kingen::report
