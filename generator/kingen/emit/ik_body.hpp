// What the bodies of the C++ and C closed-form IK kernels share (emit/cpp_ik, emit/c_ik): the steps, each atan2
// through the first octant; the branches' joint values fitted into the limits; the branches' flags. Both languages
// write the same operations in the same order, so that their kernels give the same bits.
#pragma once

#include "kingen/emit/kernel_body.hpp"
#include "kingen/ik/lower.hpp"

#include <string>
#include <vector>

namespace kingen::emit {

// How a language spells the support functions and declarations the IK body uses.
struct IkSpelling {
    std::string scalar;     // S, double
    std::string atan2;      // atan2 from the first octant: detail::atan2_by_octant, ur5_ik_atan2_by_octant
    std::string principal;  // an angle into (-period/2, period/2]: detail::principal
    std::string fit_into;   // a value into its limits, in place: detail::fit_into
    bool fit_by_pointer;    // fit_into takes &x (C) rather than x by reference (C++)
    std::string lower, upper;  // the joint limits' arrays
    std::string bool_array;    // a bool array's declaration, fmt arguments {name}, {count}, {list}
};

// The joints' periods, "p0, p1, ...": 2*pi/|k| for a solved revolute joint, else 0.
std::string ik_period_list(const ik::IkKernel& ik);

// The kernel's steps as declarations, with every atan2 spelled as IkSpelling::atan2.
std::string ik_steps(const ir::Kernel& kernel, const Language& language, const IkSpelling& spelling);

// The branches' joint values into their limits, each distinct value once (the branches of a prefix share its
// joints'), with only the code its range needs: none for a value within its limits and (-period/2, period/2];
// `principal` for an angle within a few periods of 0 whose joint's limits hold (-period/2, period/2]; else
// `fit_into`, and the branch is valid only where that fits. Reads the array `period`.
struct FittedBranches {
    std::string code;
    ir::Output branches;            // the fitted values
    std::vector<std::string> fits;  // per branch: " && f0 && f3 ..."
};
FittedBranches fit_branches(const ik::IkKernel& ik, const Language& language, const IkSpelling& spelling);

// The arrays valid (the branch solves H and its values fit), may_repeat (two roots of a step met on its way: only
// such a branch can repeat an earlier one) and singular.
std::string ik_branch_flags(const ik::IkKernel& ik, const FittedBranches& fitted, const Language& language,
                            const IkSpelling& spelling);

}  // namespace kingen::emit
