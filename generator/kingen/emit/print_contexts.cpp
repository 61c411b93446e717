#include "kingen/emit/print_contexts.hpp"

#include "kingen/symbolic/stable_order.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

namespace kingen::emit {

// GiNaC finds a context's parent by the name given here, so it must be unqualified.
using GiNaC::print_csrc_double;
using GiNaC::print_dflt;
using GiNaC::print_latex;
GINAC_IMPLEMENT_PRINT_CONTEXT(print_text, print_dflt)
GINAC_IMPLEMENT_PRINT_CONTEXT(print_tex, print_latex)
GINAC_IMPLEMENT_PRINT_CONTEXT(print_cpp, print_csrc_double)

print_text::print_text() : GiNaC::print_dflt(std::cout) {}
print_text::print_text(std::ostream& os) : GiNaC::print_dflt(os) {}
print_tex::print_tex() : GiNaC::print_latex(std::cout) {}
print_tex::print_tex(std::ostream& os) : GiNaC::print_latex(os) {}
print_cpp::print_cpp() : GiNaC::print_csrc_double(std::cout) {}
print_cpp::print_cpp(std::ostream& os, const Names& n) : GiNaC::print_csrc_double(os), names(&n) {}

std::string shortest(double value) { return fmt::format("{}", value); }

namespace {

// GiNaC's precedences: a sum inside a product or power needs parentheses, a product inside a power too.
constexpr unsigned sum_level = 40, product_level = 50, power_level = 60;

enum class Style { text, tex, cpp };
Style style(const print_text&) { return Style::text; }
Style style(const print_tex&) { return Style::tex; }
Style style(const print_cpp&) { return Style::cpp; }

// A product as coefficient × factors, with the sign of every sum factor (to an integer power) chosen so that its
// first term in stable order is positive. GiNaC makes that choice by hashes, which change between runs:
// (a − b)/2 may come out as −(b − a)/2.
struct Product {
    GiNaC::numeric coefficient = 1;
    std::vector<GiNaC::ex> factors;  // in stable order, numbers excluded
};

GiNaC::numeric term_coefficient(const GiNaC::ex& term) {
    if (GiNaC::is_a<GiNaC::numeric>(term)) return GiNaC::ex_to<GiNaC::numeric>(term);
    if (GiNaC::is_a<GiNaC::mul>(term))
        for (std::size_t i = 0; i < term.nops(); ++i)
            if (GiNaC::is_a<GiNaC::numeric>(term.op(i))) return GiNaC::ex_to<GiNaC::numeric>(term.op(i));
    return 1;
}

// Whether the sum's sign should be flipped: decided by the term that comes first once signs are ignored,
// so that a sum and its negation decide alike.
bool leads_negative(const GiNaC::ex& sum) {
    GiNaC::ex first_unsigned;
    bool first_negative = false;
    for (const GiNaC::ex& term : symbolic::sorted_operands(sum)) {
        const GiNaC::numeric k = term_coefficient(term);
        const bool negative = k.is_real() && k.is_negative();
        const GiNaC::ex unsigned_term = negative ? (-term).expand() : term;
        if (first_unsigned.is_zero() || symbolic::stable_compare(unsigned_term, first_unsigned) < 0) {
            first_unsigned = unsigned_term;
            first_negative = negative;
        }
    }
    return first_negative;
}

Product product(const GiNaC::ex& term) {
    Product p;
    if (GiNaC::is_a<GiNaC::numeric>(term)) {
        p.coefficient = GiNaC::ex_to<GiNaC::numeric>(term);
        return p;
    }
    for (const GiNaC::ex& f : GiNaC::is_a<GiNaC::mul>(term) ? symbolic::sorted_operands(term) : std::vector<GiNaC::ex>{term}) {
        if (GiNaC::is_a<GiNaC::numeric>(f)) {
            p.coefficient *= GiNaC::ex_to<GiNaC::numeric>(f);
            continue;
        }
        const bool power = GiNaC::is_a<GiNaC::power>(f) && f.op(1).info(GiNaC::info_flags::integer);
        const GiNaC::ex base = power ? f.op(0) : f;
        if (GiNaC::is_a<GiNaC::add>(base) && leads_negative(base)) {
            const long n = power ? GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_long() : 1;
            p.factors.push_back(power ? GiNaC::pow((-base).expand(), f.op(1)) : (-base).expand());
            if (n % 2 != 0) p.coefficient = -p.coefficient;
        } else {
            p.factors.push_back(f);
        }
    }
    std::sort(p.factors.begin(), p.factors.end(), symbolic::StableLess{});
    return p;
}

bool negative(const GiNaC::ex& term) {
    const GiNaC::numeric k = product(term).coefficient;
    return k.is_real() && k.is_negative();
}

// 89159/1000000 -> "0.089159": a rational with a factor 5 in a denominator that divides a power of ten came
// from a decimal the user wrote; print it so. Halves and quarters stay fractions (pi/2).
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

template <class C>
void print_number(const GiNaC::numeric& n, const C& c, unsigned level) {
    const bool parenthesise = n.is_negative() && level > sum_level && style(c) != Style::cpp;
    if (parenthesise) c.s << '(';
    if (style(c) == Style::cpp) {
        c.s << "S(" << shortest(n.to_double()) << ')';
    } else if (n.is_integer()) {
        c.s << n.to_long();
    } else if (const std::string decimal = finite_decimal(n); !decimal.empty()) {
        c.s << decimal;
    } else if (n.is_rational()) {
        if (style(c) == Style::tex) c.s << (n.is_negative() ? "-" : "") << "\\frac{" << abs(n.numer()).to_long() << "}{" << n.denom().to_long() << '}';
        else c.s << n.numer().to_long() << '/' << n.denom().to_long();
    } else {
        c.s << shortest(n.to_double());
    }
    if (parenthesise) c.s << ')';
}

template <class C>
void print_numeric(const GiNaC::numeric& n, const C& c, unsigned level) { print_number(n, c, level); }

template <class C>
void print_sum(const GiNaC::add& a, const C& c, unsigned level) {
    if (level >= sum_level) c.s << '(';
    bool first = true;
    for (const GiNaC::ex& term : symbolic::sorted_operands(a)) {
        if (first) term.print(c, sum_level);
        else if (negative(term)) { c.s << " - "; (-term).print(c, sum_level); }
        else { c.s << " + "; term.print(c, sum_level); }
        first = false;
    }
    if (level >= sum_level) c.s << ')';
}

template <class C>
void print_factors(const std::vector<GiNaC::ex>& factors, const C& c) {
    const char* separator = style(c) == Style::tex ? " " : "*";
    for (std::size_t i = 0; i < factors.size(); ++i) {
        if (i) c.s << separator;
        factors[i].print(c, product_level);
    }
}

template <class C>
void print_term(const GiNaC::ex& m, const C& c, unsigned level) {
    const Product canonical = product(m);
    GiNaC::numeric k = canonical.coefficient;
    std::vector<GiNaC::ex> numerator, denominator;
    for (const GiNaC::ex& f : canonical.factors) {
        if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) && GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative())
            denominator.push_back(GiNaC::pow(f.op(0), -f.op(1)));
        else
            numerator.push_back(f);
    }
    if (level >= product_level) c.s << '(';
    if (k.is_negative()) {
        c.s << '-';
        k = -k;
    }
    if (style(c) != Style::cpp && k.is_rational() && !k.is_integer() && finite_decimal(k).empty()) {
        if (!k.denom().is_equal(1)) denominator.insert(denominator.begin(), GiNaC::ex(k.denom()));
        k = k.numer();
    }
    const bool tex_fraction = style(c) == Style::tex && !denominator.empty();
    if (tex_fraction) c.s << "\\frac{";
    if (!k.is_equal(1) || numerator.empty()) {
        print_number(k, c, product_level);
        if (!numerator.empty()) c.s << (style(c) == Style::tex ? " " : "*");
    }
    print_factors(numerator, c);
    if (tex_fraction) {
        c.s << "}{";
        print_factors(denominator, c);
        c.s << '}';
    } else if (!denominator.empty()) {
        c.s << '/';
        if (denominator.size() > 1) c.s << '(';
        print_factors(denominator, c);
        if (denominator.size() > 1) c.s << ')';
    }
    if (level >= product_level) c.s << ')';
}

template <class C>
void print_product(const GiNaC::mul& m, const C& c, unsigned level) { print_term(m, c, level); }

template <class C>
void print_power(const GiNaC::power& p, const C& c, unsigned level) {
    const GiNaC::ex base = p.op(0), exponent = p.op(1);
    const bool is_number = GiNaC::is_a<GiNaC::numeric>(exponent);
    const GiNaC::numeric e = is_number ? GiNaC::ex_to<GiNaC::numeric>(exponent) : GiNaC::numeric(0);
    if (is_number && e.is_negative()) {  // a lone reciprocal
        print_term(p, c, level);
        return;
    }
    if (is_number && e.is_equal(GiNaC::numeric(1, 2))) {
        c.s << (style(c) == Style::tex ? "\\sqrt{" : "sqrt(");
        base.print(c, 0);
        c.s << (style(c) == Style::tex ? "}" : ")");
        return;
    }
    if (style(c) == Style::cpp) {
        if (is_number && e.is_integer() && e <= 4) {
            c.s << '(';
            for (long i = 0; i < e.to_long(); ++i) {
                if (i) c.s << '*';
                base.print(c, product_level);
            }
            c.s << ')';
        } else {
            c.s << "pow(";
            base.print(c, 0);
            c.s << ", ";
            exponent.print(c, 0);
            c.s << ')';
        }
        return;
    }
    if (level >= power_level) c.s << '(';
    base.print(c, power_level);
    c.s << (style(c) == Style::tex ? "^{" : "^");
    exponent.print(c, style(c) == Style::tex ? 0 : power_level);
    if (style(c) == Style::tex) c.s << '}';
    if (level >= power_level) c.s << ')';
}

void print_cpp_symbol(const GiNaC::symbol& s, const print_cpp& c, unsigned) {
    const auto found = c.names->find(s);
    c.s << (found != c.names->end() ? found->second : s.get_name());
}

template <class C>
void print_constant(const GiNaC::constant& k, const C& c, unsigned level) {
    if (k.is_equal(GiNaC::Pi)) c.s << (style(c) == Style::tex ? "\\pi" : "pi");
    else print_number(GiNaC::ex_to<GiNaC::numeric>(GiNaC::ex(k).evalf()), c, level);
}

// A relational's operator in C++ spelling (GiNaC exposes it only through info flags).
const char* relation(const GiNaC::relational& r) {
    if (r.info(GiNaC::info_flags::relation_less)) return " < ";
    if (r.info(GiNaC::info_flags::relation_less_or_equal)) return " <= ";
    if (r.info(GiNaC::info_flags::relation_greater)) return " > ";
    if (r.info(GiNaC::info_flags::relation_greater_or_equal)) return " >= ";
    if (r.info(GiNaC::info_flags::relation_not_equal)) return " != ";
    return " == ";
}

void print_cpp_relational(const GiNaC::relational& r, const print_cpp& c, unsigned) {
    c.s << '(';
    r.lhs().print(c, sum_level);
    c.s << relation(r);
    r.rhs().print(c, sum_level);
    c.s << ')';
}

template <class C>
void register_for() {
    GiNaC::set_print_func<GiNaC::add, C>(print_sum<C>);
    GiNaC::set_print_func<GiNaC::mul, C>(print_product<C>);
    GiNaC::set_print_func<GiNaC::power, C>(print_power<C>);
    GiNaC::set_print_func<GiNaC::numeric, C>(print_numeric<C>);
}

// GiNaC dispatches printing per (class, context) through a table filled once, here.
const bool registered = [] {
    register_for<print_text>();
    register_for<print_tex>();
    register_for<print_cpp>();
    GiNaC::set_print_func<GiNaC::constant, print_text>(print_constant<print_text>);
    GiNaC::set_print_func<GiNaC::constant, print_tex>(print_constant<print_tex>);
    GiNaC::set_print_func<GiNaC::symbol, print_cpp>(print_cpp_symbol);
    GiNaC::set_print_func<GiNaC::relational, print_cpp>(print_cpp_relational);
    return true;
}();

}  // namespace

std::string to_text(const GiNaC::ex& e) {
    std::ostringstream out;
    e.print(print_text(out));
    return out.str();
}

std::string to_tex(const GiNaC::ex& e) {
    std::ostringstream out;
    e.print(print_tex(out));
    return out.str();
}

std::string to_cpp(const GiNaC::ex& e, const print_cpp::Names& names) {
    std::ostringstream out;
    // Exact constants (pi/2, sqrt(2)/2) become doubles only now, after all folding is done.
    e.evalf().print(print_cpp(out, names));
    return out.str();
}

}  // namespace kingen::emit
