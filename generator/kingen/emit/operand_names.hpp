// The names generated code gives every symbol a kernel reads or defines: joints q[i], joint rates qd[i],
// parameters as the target language reads them, the precision, and the readable temporaries.
#pragma once

#include "kingen/emit/temporary_names.hpp"
#include "kingen/model/model.hpp"

#include <string>

namespace kingen::emit {

// How a target language spells a parameter (fmt pattern, {} the name) and the working precision.
struct OperandSpelling {
    std::string parameter;  // "S(p.{})" in C++, "p->{}" in C
    std::string precision;  // the tolerance of guarded formulas for the kernel's scalar type
};

SymbolNames operand_names(const model::Model& model, const ir::Kernel& kernel, const OperandSpelling& spelling);

// Which arguments a kernel reads, so that generated code marks only the others unused.
struct Reads {
    bool q = false, qd = false, p = false;
};
Reads reads(const model::Model& model, const ir::Kernel& kernel);

}  // namespace kingen::emit
