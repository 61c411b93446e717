// A total order on expressions that depends only on their structure and names, never on GiNaC's hashes,
// which change from run to run: it makes printed output and term-by-term passes reproducible.
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace kingen::symbolic {

// <0, 0, >0 like strcmp. Symbols compare by name (ties: a user's before a temporary, then in creation order),
// numbers by value, sums and products by sorted operands.
int stable_compare(const GiNaC::ex& a, const GiNaC::ex& b);

struct StableLess {
    bool operator()(const GiNaC::ex& a, const GiNaC::ex& b) const { return stable_compare(a, b) < 0; }
};

// The operands of a sum or product (or the expression itself otherwise) in stable order.
std::vector<GiNaC::ex> sorted_operands(const GiNaC::ex& e);

}  // namespace kingen::symbolic
