// The non-template part of the printing all print contexts share: signs, decimals and the common notations.
#include "kingen/symbolic/stable_printing.hpp"

#include "kingen/symbolic/is_a.hpp"

#include <algorithm>

namespace kingen::symbolic::printing {

Product product(const GiNaC::ex& term) {
    Product p;
    if (symbolic::is_a<GiNaC::numeric>(term)) {
        p.coefficient = GiNaC::ex_to<GiNaC::numeric>(term);
        return p;
    }
    for (const GiNaC::ex& f : symbolic::is_a<GiNaC::mul>(term) ? sorted_operands(term) : std::vector<GiNaC::ex>{term}) {
        if (symbolic::is_a<GiNaC::numeric>(f)) {
            p.coefficient *= GiNaC::ex_to<GiNaC::numeric>(f);
            continue;
        }
        const bool power = symbolic::is_a<GiNaC::power>(f) && f.op(1).info(GiNaC::info_flags::integer);
        const GiNaC::ex base = power ? f.op(0) : f;
        if (symbolic::is_a<GiNaC::add>(base) && leads_negative(base)) {
            const long n = power ? GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_long() : 1;
            p.factors.push_back(power ? GiNaC::pow((-base).expand(), f.op(1)) : (-base).expand());
            if (n % 2 != 0) p.coefficient = -p.coefficient;
        } else {
            p.factors.push_back(f);
        }
    }
    std::sort(p.factors.begin(), p.factors.end(), StableLess{});
    return p;
}

bool negative(const GiNaC::ex& term) {
    const GiNaC::numeric k = product(term).coefficient;
    return k.is_real() && k.is_negative();
}

std::string finite_decimal(const GiNaC::numeric& n) {
    if (!n.is_rational() || n.is_integer()) return "";
    GiNaC::numeric d = n.denom();
    int twos = 0, fives = 0;
    while (GiNaC::irem(d, 2).is_zero()) { d = d / 2; ++twos; }
    while (GiNaC::irem(d, 5).is_zero()) { d = d / 5; ++fives; }
    if (!d.is_equal(1) || fives == 0) return "";
    const int places = std::max(twos, fives);
    const GiNaC::numeric scaled = abs(n) * GiNaC::numeric(10).power(places);
    std::ostringstream digits;
    digits << scaled;  // an integer now
    std::string s = digits.str();
    if (static_cast<int>(s.size()) <= places) s.insert(0, static_cast<std::size_t>(places) + 1 - s.size(), '0');
    s.insert(s.size() - static_cast<std::size_t>(places), ".");
    return (n.is_negative() ? "-" : "") + s;
}

bool is_fraction(const GiNaC::numeric& n) { return n.is_rational() && !n.is_integer() && finite_decimal(n).empty(); }

void slash(const GiNaC::print_context& c, const Printer& numerator, const Printer& denominator, bool product) {
    numerator();
    c.s << '/';
    if (product) c.s << '(';
    denominator();
    if (product) c.s << ')';
}

void superscript(const GiNaC::ex& base, const GiNaC::ex& exponent, const GiNaC::print_context& c, unsigned level,
                 const char* open, const char* close, unsigned exponent_level) {
    if (level >= power_level) c.s << '(';
    base.print(c, power_level);
    c.s << open;
    exponent.print(c, exponent_level);
    c.s << close;
    if (level >= power_level) c.s << ')';
}

}  // namespace kingen::symbolic::printing
