#include "kingen/derive/contract_trig.hpp"

#include "kingen/symbolic/is_a.hpp"
#include "kingen/symbolic/stable_order.hpp"
#include "kingen/symbolic/trig_call.hpp"
#include "kingen/derive/trig.hpp"

#include <map>

namespace kingen::derive {
namespace {

using symbolic::is_cos;
using symbolic::is_sin;

// The factors of a term, powers with integer exponents spelled out (c² = c·c), in stable order.
std::vector<GiNaC::ex> factors(const GiNaC::ex& term) {
    std::vector<GiNaC::ex> out;
    for (const GiNaC::ex& f : symbolic::sorted_operands(symbolic::is_a<GiNaC::mul>(term) ? term : GiNaC::ex(term))) {
        if (symbolic::is_a<GiNaC::power>(f) && f.op(1).info(GiNaC::info_flags::posint) &&
            (is_cos(f.op(0)) || is_sin(f.op(0)))) {
            for (long i = 0; i < GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_long(); ++i) out.push_back(f.op(0));
        } else {
            out.push_back(f);
        }
    }
    return out;
}

// One contraction: finds a term pair matching an addition theorem and returns the sum with it replaced.
bool contract_once(std::vector<GiNaC::ex>& terms, const std::vector<GiNaC::symbol>& joints) {
    std::map<GiNaC::ex, std::size_t, GiNaC::ex_is_less> index;
    for (std::size_t i = 0; i < terms.size(); ++i) index.emplace(terms[i], i);
    for (std::size_t i = 0; i < terms.size(); ++i) {
        const std::vector<GiNaC::ex> f = factors(terms[i]);
        for (std::size_t a = 0; a < f.size(); ++a)
            for (std::size_t b = a + 1; b < f.size(); ++b) {
                const bool cc = is_cos(f[a]) && is_cos(f[b]);
                // For sin·cos, let A be the sine's angle and B the cosine's.
                const bool sc = (is_sin(f[a]) && is_cos(f[b])) || (is_cos(f[a]) && is_sin(f[b]));
                if (!cc && !sc) continue;
                const GiNaC::ex A = (is_sin(f[b]) ? f[b] : f[a]).op(0), B = (is_sin(f[b]) ? f[a] : f[b]).op(0);
                const GiNaC::ex rest = (terms[i] / (f[a] * f[b])).expand();
                // cos A cos B ∓ sin A sin B = cos(A ± B);  sin A cos B ± cos A sin B = sin(A ± B).
                const GiNaC::ex partner_base = cc ? GiNaC::sin(A) * GiNaC::sin(B) : GiNaC::cos(A) * GiNaC::sin(B);
                for (const int sign : {1, -1}) {
                    const GiNaC::ex partner = ((cc ? -sign : sign) * rest * partner_base).expand();
                    const auto found = index.find(partner);
                    if (found == index.end() || found->second == i) continue;
                    const auto [c, s] = cos_sin(A + sign * B, joints);
                    const GiNaC::ex merged = (rest * (cc ? c : s)).expand();
                    const std::size_t j = found->second;
                    terms.erase(terms.begin() + static_cast<long>(std::max(i, j)));
                    terms.erase(terms.begin() + static_cast<long>(std::min(i, j)));
                    terms.push_back(merged);
                    return true;
                }
            }
    }
    return false;
}

std::vector<GiNaC::ex> sorted_terms(const GiNaC::ex& sum) {
    return symbolic::is_a<GiNaC::add>(sum) ? symbolic::sorted_operands(sum) : std::vector<GiNaC::ex>{sum};
}

}  // namespace

GiNaC::ex contract_trig(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& joints) {
    GiNaC::ex sum = e.expand();
    for (std::vector<GiNaC::ex> terms = sorted_terms(sum); contract_once(terms, joints); terms = sorted_terms(sum)) {
        GiNaC::ex rebuilt = 0;
        for (const GiNaC::ex& t : terms) rebuilt += t;
        sum = rebuilt.expand();
    }
    return sum;
}

GiNaC::ex simplify_trig(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& joints) {
    const GiNaC::ex contracted = contract_trig(e, joints);
    const GiNaC::ex w = GiNaC::wild(0);
    GiNaC::ex reduced = e.expand();
    for (GiNaC::ex previous; !reduced.is_equal(previous);) {
        previous = reduced;
        reduced = reduced.subs(GiNaC::pow(GiNaC::sin(w), 2) == 1 - GiNaC::pow(GiNaC::cos(w), 2), GiNaC::subs_options::algebraic)
                      .expand();
    }
    reduced = contract_trig(reduced, joints);
    const auto terms = [](const GiNaC::ex& x) { return symbolic::is_a<GiNaC::add>(x) ? x.nops() : 1; };
    return terms(reduced) < terms(contracted) ? reduced : contracted;
}

}  // namespace kingen::derive
