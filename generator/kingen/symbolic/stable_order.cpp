#include "kingen/symbolic/stable_order.hpp"
#include "kingen/symbolic/is_a.hpp"
#include "kingen/symbolic/temporary.hpp"

#include <algorithm>
#include <sstream>

namespace kingen::symbolic {
namespace {

enum Rank { symbol_rank, power_rank, function_rank, mul_rank, add_rank, numeric_rank, constant_rank, relational_rank, other_rank };

// The exact classes first, one pointer comparison each (see is_a.hpp): the stable order ranks both sides of
// every comparison, and comparisons are most of what the optimiser does.
int rank(const GiNaC::ex& e) {
    if (is_exactly<GiNaC::symbol>(e)) return symbol_rank;
    if (is_exactly<GiNaC::mul>(e)) return mul_rank;
    if (is_exactly<GiNaC::add>(e)) return add_rank;
    if (is_exactly<GiNaC::numeric>(e)) return numeric_rank;
    if (is_exactly<GiNaC::power>(e)) return power_rank;
    if (is_exactly<GiNaC::function>(e)) return function_rank;
    // Subclasses (realsymbol, fderivative) and the rest.
    if (GiNaC::is_a<GiNaC::symbol>(e)) return symbol_rank;
    if (GiNaC::is_a<GiNaC::function>(e)) return function_rank;
    if (GiNaC::is_a<GiNaC::constant>(e)) return constant_rank;
    if (GiNaC::is_a<GiNaC::relational>(e)) return relational_rank;
    return other_rank;
}

// A relational's operator as a number (GiNaC exposes it only through info flags).
int relation(const GiNaC::ex& r) {
    const unsigned flags[] = {GiNaC::info_flags::relation_equal, GiNaC::info_flags::relation_not_equal,
                              GiNaC::info_flags::relation_less, GiNaC::info_flags::relation_less_or_equal,
                                       GiNaC::info_flags::relation_greater, GiNaC::info_flags::relation_greater_or_equal};
    for (int i = 0; i < 6; ++i)
        if (r.info(flags[i])) return i;
    return 6;
}

int compare_strings(const std::string& a, const std::string& b) { return a < b ? -1 : (b < a ? 1 : 0); }

int compare_numbers(unsigned a, unsigned b) { return a < b ? -1 : (b < a ? 1 : 0); }

// By name; a user's symbol and a temporary of one name (a parameter s0 and sin's s0): the user's first; two
// distinct symbols that still tie: in creation order.
int compare_symbols(const GiNaC::symbol& a, const GiNaC::symbol& b) {
    if (const int c = compare_strings(a.get_name(), b.get_name())) return c;
    if (const int c = compare_numbers(is_temporary(a), is_temporary(b))) return c;
    return compare_numbers(serial(a), serial(b));
}

int compare_lists(const std::vector<GiNaC::ex>& a, const std::vector<GiNaC::ex>& b) {
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
        if (const int c = stable_compare(a[i], b[i])) return c;
    return a.size() < b.size() ? -1 : (b.size() < a.size() ? 1 : 0);
}

std::vector<GiNaC::ex> operands(const GiNaC::ex& e) {
    std::vector<GiNaC::ex> out;
    for (std::size_t i = 0; i < e.nops(); ++i) out.push_back(e.op(i));
    return out;
}

GiNaC::numeric term_coefficient(const GiNaC::ex& term) {
    if (symbolic::is_a<GiNaC::numeric>(term)) return GiNaC::ex_to<GiNaC::numeric>(term);
    if (symbolic::is_a<GiNaC::mul>(term))
        for (std::size_t i = 0; i < term.nops(); ++i)
            if (symbolic::is_a<GiNaC::numeric>(term.op(i))) return GiNaC::ex_to<GiNaC::numeric>(term.op(i));
    return 1;
}

// A product's operands with every sum factor's sign chosen by leads_negative, the flips folded into its number:
// the same whichever sign GiNaC gave the sums. A product without sum factors keeps its operands.
std::vector<GiNaC::ex> signed_operands(const GiNaC::ex& product) {
    std::vector<GiNaC::ex> out;
    GiNaC::numeric sign = 1;
    bool flipped = false;
    for (std::size_t i = 0; i < product.nops(); ++i) {
        const GiNaC::ex f = product.op(i);
        if (symbolic::is_a<GiNaC::add>(f) && leads_negative(f)) {
            out.push_back((-f).expand());
            sign = -sign;
            flipped = true;
        } else {
            out.push_back(f);
        }
    }
    if (!flipped) return out;
    const auto number = std::find_if(out.begin(), out.end(), [](const GiNaC::ex& f) { return symbolic::is_a<GiNaC::numeric>(f); });
    if (number != out.end()) *number = *number * sign;
    else if (sign.is_negative()) out.push_back(-1);
    return out;
}

}  // namespace

bool leads_negative(const GiNaC::ex& sum) {
    GiNaC::ex first_unsigned;
    bool first_negative = false;
    for (const GiNaC::ex& term : sorted_operands(sum)) {
        const GiNaC::numeric k = term_coefficient(term);
        const bool negative = k.is_real() && k.is_negative();
        const GiNaC::ex unsigned_term = negative ? (-term).expand() : term;
        if (first_unsigned.is_zero() || stable_compare(unsigned_term, first_unsigned) < 0) {
            first_unsigned = unsigned_term;
            first_negative = negative;
        }
    }
    return first_negative;
}

std::vector<GiNaC::ex> sorted_operands(const GiNaC::ex& e) {
    if (!symbolic::is_a<GiNaC::add>(e) && !symbolic::is_a<GiNaC::mul>(e)) return {e};
    std::vector<GiNaC::ex> out = operands(e);
    std::sort(out.begin(), out.end(), StableLess{});
    return out;
}

int stable_compare(const GiNaC::ex& a, const GiNaC::ex& b) {
    const int kind = rank(a);
    if (const int r = kind - rank(b)) return r < 0 ? -1 : 1;
    switch (kind) {
    case symbol_rank: return compare_symbols(GiNaC::ex_to<GiNaC::symbol>(a), GiNaC::ex_to<GiNaC::symbol>(b));
    case numeric_rank: {
        const GiNaC::numeric& x = GiNaC::ex_to<GiNaC::numeric>(a);
        const GiNaC::numeric& y = GiNaC::ex_to<GiNaC::numeric>(b);
        return x.is_equal(y) ? 0 : (x < y ? -1 : 1);
    }
    case function_rank: {
        const std::string fa = GiNaC::ex_to<GiNaC::function>(a).get_name();
        const std::string fb = GiNaC::ex_to<GiNaC::function>(b).get_name();
        if (const int c = compare_strings(fa, fb)) return c;
        return compare_lists(operands(a), operands(b));
    }
    case add_rank: return compare_lists(sorted_operands(a), sorted_operands(b));
    case mul_rank: {
        std::vector<GiNaC::ex> x = signed_operands(a), y = signed_operands(b);
        std::sort(x.begin(), x.end(), StableLess{});
        std::sort(y.begin(), y.end(), StableLess{});
        return compare_lists(x, y);
    }
    case power_rank: return compare_lists(operands(a), operands(b));
    // GiNaC prints a relational's sides in hash order: compare them by structure instead.
    case relational_rank:
        if (const int c = relation(a) - relation(b)) return c < 0 ? -1 : 1;
        return compare_lists(operands(a), operands(b));
    default: break;
    }
    // Constants (Pi) and anything else: by their printed form, which has no term order to vary.
    std::ostringstream sa, sb;
    sa << a;
    sb << b;
    return compare_strings(sa.str(), sb.str());
}

}  // namespace kingen::symbolic
