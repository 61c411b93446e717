// Whether an expression is a constant: free of every symbol (joints, parameters, temporaries).
#pragma once

#include <ginac/ginac.h>

namespace kingen::derive {

inline bool is_constant(const GiNaC::ex& e) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) return false;
    for (std::size_t i = 0; i < e.nops(); ++i)
        if (!is_constant(e.op(i))) return false;
    return true;
}

}  // namespace kingen::derive
