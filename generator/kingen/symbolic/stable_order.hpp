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

// A strict weak order for the keys of a lookup map: GiNaC's hash, then structure. GiNaC's ex_is_less is none on
// relationals (1.8.6): two of one operator whose hashes collide compare greater each way, so a map keyed by it
// takes t1 >= -k e t1 for t2 >= -k e t2, whose hashes collide often (300 such: 68 hashes), and which of them it
// takes follows the run's hashes.
struct KeyLess {
    bool operator()(const GiNaC::ex& a, const GiNaC::ex& b) const {
        const unsigned ha = a.gethash(), hb = b.gethash();
        return ha != hb ? ha < hb : stable_compare(a, b) < 0;
    }
};

// The operands of a sum or product (or the expression itself otherwise) in stable order.
std::vector<GiNaC::ex> sorted_operands(const GiNaC::ex& e);

// Whether a sum's sign is to be flipped for a canonical form: decided by the term that comes first once signs
// are ignored, so that a sum and its negation decide alike. GiNaC chooses the sign of a sum inside a product by
// hashes: (a − b)/2 may come out as −(b − a)/2.
bool leads_negative(const GiNaC::ex& sum);

}  // namespace kingen::symbolic
