// Symbols in expressions: whether there are any (a constant), and which.
#pragma once

#include <ginac/ginac.h>

#include <set>

namespace kingen::symbolic {

inline bool is_constant(const GiNaC::ex& e) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) return false;
    for (std::size_t i = 0; i < e.nops(); ++i)
        if (!is_constant(e.op(i))) return false;
    return true;
}

using SymbolSet = std::set<GiNaC::ex, GiNaC::ex_is_less>;

// Adds every symbol in `e` to `out`.
inline void collect_symbols(const GiNaC::ex& e, SymbolSet& out) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) out.insert(e);
    for (std::size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out);
}

}  // namespace kingen::symbolic
