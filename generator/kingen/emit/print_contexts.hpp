// GiNaC print contexts for kingen's output formats, one subclass per format. Sums and products print their
// operands in a stable order (GiNaC's own order follows hashes that change between runs), numbers print
// exactly or as the shortest decimal that reads back to the same double.
#pragma once

#include "kingen/symbolic/print_text.hpp"

#include <ginac/ginac.h>

#include <map>
#include <string>

namespace kingen::emit {

// Plain text lives in symbolic/, so that the model's diagnostics quote expressions as the output prints them.
using symbolic::print_text;
using symbolic::shortest;
using symbolic::to_text;

// LaTeX: l_{1} \cos(\varphi_{1}) + ...
class print_tex : public GiNaC::print_latex {
    GINAC_DECLARE_PRINT_CONTEXT(print_tex, GiNaC::print_latex)
public:
    explicit print_tex(std::ostream& os);
};

// C++ for a scalar type S: constants as S(literal), symbols by the names given (q[0], S(p.h), t3).
class print_cpp : public GiNaC::print_csrc_double {
    GINAC_DECLARE_PRINT_CONTEXT(print_cpp, GiNaC::print_csrc_double)
public:
    using Names = std::map<GiNaC::ex, std::string, GiNaC::ex_is_less>;
    print_cpp(std::ostream& os, const Names& names);
    const Names* names = nullptr;
};

// C99: the C++ context's code but for numbers, plain double literals (0.425, 2.0, 1e-05), so that a C kernel runs
// the same floating-point operations in the same order as its C++ twin, and 1.0/2.0 is never integer division.
class print_c : public print_cpp {
    GINAC_DECLARE_PRINT_CONTEXT(print_c, print_cpp)
public:
    print_c(std::ostream& os, const Names& names);
};

std::string to_tex(const GiNaC::ex& e);
std::string to_cpp(const GiNaC::ex& e, const print_cpp::Names& names);
std::string to_c(const GiNaC::ex& e, const print_cpp::Names& names);

// The same as a double literal in C and C++: "2.0", not "2" (an int).
std::string double_literal(double value);

}  // namespace kingen::emit
