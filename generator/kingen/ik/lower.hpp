// An IK derivation as a straight-line kernel: every branch of the solution tree written out (the ± of each
// two-solution step), each with its validity, checked against H through the forward kinematics of its own cos
// and sin, and its singular flag.
#pragma once

#include "kingen/ik/derivation.hpp"
#include "kingen/ir/kernel.hpp"
#include "kingen/model/model.hpp"

#include <ginac/ginac.h>

#include <cmath>

#include <vector>

namespace kingen::ik {

// An interval of real numbers, for what the emitter needs to wrap (its ends may be infinite).
struct Interval {
    double low = -HUGE_VAL, high = HUGE_VAL;
};

// The smallest interval holding both.
inline Interval hull(const Interval& a, const Interval& b) {
    return {a.low < b.low ? a.low : b.low, a.high > b.high ? a.high : b.high};
}

struct Lowered {
    ir::Kernel kernel;
    std::vector<Interval> ranges;  // per entry of kernel.outputs[0] (branches × dof, row-major): where its value lies
};

// The symbols the kernel reads besides the parameters and ir::precision(): H's entries (Chain::target, row-major,
// 3 × 4) and the free joints' symbols (Model::joints[free[k]].symbol). A branch's `valid` is 0 where it does not
// solve H, 2 where it may repeat an earlier branch (two roots of a step met on its way), else 1.
Lowered lower(const model::Model& model, const Derivation& derivation);

// The entries of H (row-major indices into Chain::target) that the kernel reads: those its equations use, and the
// position.
std::vector<int> read_entries(const Derivation& derivation);

// An IK kernel with what its emitter states besides the code.
struct IkKernel {
    ir::Kernel kernel;
    std::vector<Interval> ranges;         // Lowered::ranges
    std::vector<Interval> limits;         // per joint, at the parameters' defaults; infinite where it has none
    std::vector<int> free;                // the joints the kernel takes as inputs
    std::vector<double> period;           // per joint: 2π/|k| for a solved revolute joint (φ = c + k q), else 0
    int branches = 0;
    long long max_solutions = 0;          // branches × the 2π variants the joint limits allow
    std::vector<int> reads;               // read_entries
    std::vector<GiNaC::symbol> target;    // H's entries as the kernel's steps name them (Chain::target)
    std::vector<std::string> derivation;  // one line per step: the joint, the pattern, the equations
};

// Derives, lowers and describes the IK of `output`; throws kingen::Error at its `ik:` entry.
IkKernel ik_kernel(const model::Model& model, const model::IkOutput& output);

}  // namespace kingen::ik
