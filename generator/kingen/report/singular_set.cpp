// Common factors of a sum's terms, found by exact comparison of their factors (no polynomial factorisation: the
// factors are sines and cosines).
#include "kingen/report/singular_set.hpp"

#include "kingen/symbolic/is_a.hpp"
#include "kingen/symbolic/stable_order.hpp"

namespace kingen::report {
namespace {

std::vector<GiNaC::ex> factors(const GiNaC::ex& term) {
    if (!symbolic::is_a<GiNaC::mul>(term)) return {term};
    return symbolic::sorted_operands(term);
}

bool holds_joint(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& joints) {
    for (const GiNaC::symbol& q : joints)
        if (e.has(q)) return true;
    return false;
}

}  // namespace

std::vector<GiNaC::ex> singular_factors(const GiNaC::ex& determinant, const std::vector<GiNaC::symbol>& joints) {
    std::vector<GiNaC::ex> common, out;
    if (symbolic::is_a<GiNaC::add>(determinant)) {
        const std::vector<GiNaC::ex> terms = symbolic::sorted_operands(determinant);
        for (const GiNaC::ex& f : factors(terms.front())) {
            bool shared = true;
            for (const GiNaC::ex& term : terms) {
                bool found = false;
                for (const GiNaC::ex& g : factors(term)) found = found || g.is_equal(f);
                shared = shared && found;
            }
            if (shared) common.push_back(f);
        }
        GiNaC::ex rest = 0;
        for (const GiNaC::ex& term : terms) {
            GiNaC::ex reduced = term;
            for (const GiNaC::ex& f : common) reduced = reduced / f;
            rest += reduced;
        }
        common.push_back(rest);
    } else {
        common = factors(determinant);
    }
    for (const GiNaC::ex& f : common) {
        // sin(q)^2 = 0 where sin(q) = 0; a denominator never vanishes to make the determinant 0.
        const bool power = symbolic::is_a<GiNaC::power>(f);
        if (power && symbolic::is_a<GiNaC::numeric>(f.op(1)) && GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative()) continue;
        const GiNaC::ex base = power ? f.op(0) : f;
        if (holds_joint(base, joints)) out.push_back(base);
    }
    return out;
}

}  // namespace kingen::report
