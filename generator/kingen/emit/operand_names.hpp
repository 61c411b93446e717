// The names generated code gives every symbol a kernel reads or defines: joints q[i], joint rates qd[i],
// parameters as the target language reads them, the precision, and the readable temporaries.
#pragma once

#include "kingen/emit/temporary_names.hpp"
#include "kingen/model/model.hpp"

#include <string>

namespace kingen::emit {

// How a target language spells a parameter (fmt pattern, {} the name), the working precision and an entry of
// the result of the kernel called first (fmt pattern: {0} the variable, {1} row, {2} column, {3} column-major index).
struct OperandSpelling {
    std::string parameter;   // "S(p.{})" in C++, "p->{}" in C
    std::string precision;   // the tolerance of guarded formulas for the kernel's scalar type
    std::string base_entry;  // "{0}({1}, {2})" in C++, "{0}[{3}]" in C
};

// The variable holding the result of the kernel a kernel calls first: H_f16 for pose_f16.
std::string base_variable(const ir::Base& base);
// The inputs passed on to that kernel, each followed by ", ": "q, ", or "q, qd, ".
std::string base_inputs(const ir::Base& base);

SymbolNames operand_names(const model::Model& model, const ir::Kernel& kernel, const OperandSpelling& spelling);

// Which arguments a kernel reads, so that generated code marks only the others unused. A kernel that calls
// another passes it q and p.
struct Reads {
    bool q = false, qd = false, p = false;
};
Reads reads(const model::Model& model, const ir::Kernel& kernel);

}  // namespace kingen::emit
