// Operation counts of a kernel's straight-line program, read from the right-hand sides of its steps.
#pragma once

#include "kingen/ir/kernel.hpp"

#include <string>

namespace kingen::opt {

// An n-term sum is n − 1 additions (subtractions included), an n-factor product n − 1 multiplications,
// a negation (factor −1) is free, x^k for an integer k > 1 is k − 1 multiplications, a negative exponent
// one division more; x^(k/2) is a sqrt. cos(a) and sin(a) of one angle form one sincos, whose argument is
// counted once.
struct OpCount {
    int add = 0, mul = 0, div = 0;
    int sincos = 0;         // cos/sin pairs of one angle
    int sin = 0, cos = 0;   // calls without their partner
    int sqrt = 0, atan2 = 0;
    int select = 0;         // conditionals (guarded formulas), each with one comparison
    int temporaries = 0;    // steps

    int arithmetic() const { return add + mul + div; }
    int calls() const { return sincos + sin + cos + sqrt + atan2; }
};

OpCount count_ops(const ir::Kernel& kernel);

// "ops: 12 mul, 9 add, 0 div, 6 sincos, 31 temporaries", with sin, cos, sqrt, atan2, select where present.
std::string ops_summary(const OpCount& count);
// The kernel's, naming the kernel it calls first, whose operations are not counted.
std::string ops_summary(const ir::Kernel& k);

}  // namespace kingen::opt
