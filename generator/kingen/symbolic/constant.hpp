// Symbols in expressions: whether there are any (a constant), and which.
#pragma once

#include "kingen/symbolic/temporary.hpp"

#include <ginac/ginac.h>

#include <set>
#include <unordered_set>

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

// Calls visit(symbol) for every occurrence of a symbol in `e`.
template <class Visit>
void for_each_symbol(const GiNaC::ex& e, const Visit& visit) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
        visit(GiNaC::ex_to<GiNaC::symbol>(e));
    } else if (GiNaC::is_a<GiNaC::expairseq>(e)) {  // the coefficients are numbers
        for (const GiNaC::expair& pair : detail::pairs(GiNaC::ex_to<GiNaC::expairseq>(e))) for_each_symbol(pair.rest, visit);
    } else {
        for (std::size_t i = 0; i < e.nops(); ++i) for_each_symbol(e.op(i), visit);
    }
}

// Adds every symbol in `e` to `out`.
inline void collect_symbols(const GiNaC::ex& e, SymbolSet& out) {
    for_each_symbol(e, [&](const GiNaC::symbol& s) { out.insert(s); });
}

// Symbols by serial number: the set the passes that run over every step of a kernel keep (dead code, trig
// hoisting), where comparing expressions would cost more than the walk.
using SerialSet = std::unordered_set<unsigned>;

inline void collect_serials(const GiNaC::ex& e, SerialSet& out) {
    for_each_symbol(e, [&](const GiNaC::symbol& s) { out.insert(serial(s)); });
}

inline bool contains(const SerialSet& set, const GiNaC::symbol& s) { return set.count(serial(s)) > 0; }

}  // namespace kingen::symbolic
