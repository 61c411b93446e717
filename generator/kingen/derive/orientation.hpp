// Orientation parametrisations: the twelve Euler sequences (moving axes), roll-pitch-yaw, quaternion and
// axis-angle; the product that builds R from the angles and the atan2 formulas that take them back out,
// with the singular set and the convention used there.
#pragma once

#include "kingen/model/orientations.hpp"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace kingen::derive {

using model::Parametrisation;

// The names of the components, e.g. {"phi", "theta", "psi"}, {"roll", "pitch", "yaw"}, {"w", "x", "y", "z"}.
std::vector<std::string> components(const Parametrisation& as);

// R as the product of elementary rotations of an Euler sequence or RPY (as.angles()), in the given angles
// (2.17, 2.19), and the product written out ("Rz(phi) Ry(theta) Rz(psi)").
GiNaC::matrix orientation_product(const Parametrisation& as, const std::vector<GiNaC::ex>& angles);
std::string product_text(const Parametrisation& as);

// The components as expressions in R's entries. Euler sequences and RPY are singular where the middle
// angle's sin (proper Euler) or cos (Tait-Bryan, RPY) vanishes; there the last moving-axis angle is set to 0.
struct Inverse {
    std::vector<GiNaC::ex> regular;   // the textbook atan2 formulas away from the singular set (Loesung 2.2, 2.3)
    std::vector<GiNaC::ex> robust;    // what kernels evaluate: the same, the last angle read from R_i(a)^T R instead,
                                      // exact near the singular set; the axis-angle axis divided by 1 on it, so
                                      // that no operand raises a floating-point exception
    std::vector<GiNaC::ex> singular;  // the convention on the singular set (Euler, RPY); empty otherwise
    GiNaC::ex distance;               // |sin| or |cos| of the middle angle, ≥ 0; singular where it is 0
    std::string singular_set;         // e.g. "sin(theta) = 0", and what is determinable there
};
Inverse inverse(const Parametrisation& as, const GiNaC::matrix& R);

}  // namespace kingen::derive
