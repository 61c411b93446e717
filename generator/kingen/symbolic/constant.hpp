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

namespace detail {
// The terms of a sum or the factors of a product as GiNaC stores them, (rest, numeric coefficient) pairs:
// op(i) would build a new expression for each pair with a coefficient, and collecting symbols runs over every
// step of every kernel. seq is protected; a pointer to it may be formed through a derived class.
inline const GiNaC::epvector& pairs(const GiNaC::expairseq& e) {
    struct Access : GiNaC::expairseq {
        static const GiNaC::epvector& of(const GiNaC::expairseq& e) { return e.*(&Access::seq); }
    };
    return Access::of(e);
}
}  // namespace detail

// Adds every symbol in `e` to `out`.
inline void collect_symbols(const GiNaC::ex& e, SymbolSet& out) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
        out.insert(e);
    } else if (GiNaC::is_a<GiNaC::expairseq>(e)) {  // the coefficients are numbers
        for (const GiNaC::expair& pair : detail::pairs(GiNaC::ex_to<GiNaC::expairseq>(e))) collect_symbols(pair.rest, out);
    } else {
        for (std::size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out);
    }
}

}  // namespace kingen::symbolic
