// The printing of numbers, sums, products and powers that every print context shares, written once: sums and
// products print their operands in stable order (GiNaC's own order follows hashes that change between runs).
// A format is a hook set N (see symbolic/print_text.cpp and emit/print_contexts.cpp) that says what it writes its
// own way:
// context                 the print context the hooks are for
// exact                   numbers exactly (3/4, 0.425; a term's fraction moves to its denominator: 3*x/4), a
//                         fraction as fraction(n); or every number as the double literal(value)
// times                   the product operator
// quotient(c, n, d, p)    numerator n over denominator d (p: d is a product)
// sqrt_open, sqrt_close   around a square root's argument
// power(b, e, c, level)   b^e for exponents other than 1/2 and negative numbers (those are sqrt and quotients)
// pi                      pi's name, or nullptr to write its value
// open, close, plus, minus, negate, number(s): the parentheses, operators and a number's spelling s as written;
//                         the plain formats take Punctuation's (as they are), MathML writes elements
#pragma once

#include "kingen/symbolic/is_a.hpp"
#include "kingen/symbolic/print_text.hpp"
#include "kingen/symbolic/stable_order.hpp"

#include <ginac/ginac.h>

#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace kingen::symbolic::printing {

// GiNaC's precedences: a sum inside a product or power needs parentheses, a product inside a power too.
constexpr unsigned sum_level = 40, product_level = 50, power_level = 60;

// A product as coefficient × factors, with the sign of every sum factor (to an integer power) chosen so that its
// first term in stable order is positive. GiNaC makes that choice by hashes, which change between runs:
// (a − b)/2 may come out as −(b − a)/2.
struct Product {
    GiNaC::numeric coefficient = 1;
    std::vector<GiNaC::ex> factors;  // in stable order, numbers excluded
};
Product product(const GiNaC::ex& term);

// Whether a sum's term prints after " - ".
bool negative(const GiNaC::ex& term);

// 89159/1000000 -> "0.089159": a rational with a factor 5 in a denominator that divides a power of ten came
// from a decimal the user wrote; print it so. Halves and quarters stay fractions (pi/2). "" otherwise.
std::string finite_decimal(const GiNaC::numeric& n);

// A number that exact formats write as a fraction: 1/3, not 0.333...
bool is_fraction(const GiNaC::numeric& n);

// ---- What the formats write alike, used by their hook sets ----

// The punctuation of the plain formats (text, LaTeX, code): "(", " + ", "-2" as they are.
struct Punctuation {
    static constexpr const char *open = "(", *close = ")", *plus = " + ", *minus = " - ", *negate = "-";
    static const std::string& number(const std::string& spelling) { return spelling; }
};

using Printer = std::function<void()>;

// numerator/denominator, the denominator in parentheses when it is a product.
void slash(const GiNaC::print_context& c, const Printer& numerator, const Printer& denominator, bool product);

// base^exponent, in parentheses inside another power.
void superscript(const GiNaC::ex& base, const GiNaC::ex& exponent, const GiNaC::print_context& c, unsigned level,
                 const char* open, const char* close, unsigned exponent_level);

// ---- The printing all formats share ----

template <class N>
std::string spelling(const GiNaC::numeric& n) {
    if constexpr (N::exact) {
        if (n.is_integer()) return std::to_string(n.to_long());
        if (std::string decimal = finite_decimal(n); !decimal.empty()) return decimal;
        if (n.is_rational()) return N::fraction(n);
        return shortest(n.to_double());
    } else {
        return N::literal(n.to_double());
    }
}

template <class N>
void print_number(const GiNaC::numeric& n, const typename N::context& c, unsigned level) {
    if constexpr (N::exact) {
        // What no double holds (I, 1.0E400) only diagnostics quote: in GiNaC's notation, which has no term order.
        if (!n.is_real() || !std::isfinite(n.to_double())) {
            n.print(GiNaC::print_dflt(c.s), level);
            return;
        }
    }
    const std::string s = spelling<N>(n);
    const bool parenthesise = level > sum_level && s.front() == '-';  // a*(-2), not a*-2
    c.s << (parenthesise ? N::open : "") << N::number(s) << (parenthesise ? N::close : "");
}

template <class N>
void print_sum(const GiNaC::add& a, const typename N::context& c, unsigned level) {
    if (level >= sum_level) c.s << N::open;
    bool first = true;
    for (const GiNaC::ex& term : sorted_operands(a)) {
        if (first) term.print(c, sum_level);
        else if (negative(term)) { c.s << N::minus; (-term).print(c, sum_level); }
        else { c.s << N::plus; term.print(c, sum_level); }
        first = false;
    }
    if (level >= sum_level) c.s << N::close;
}

template <class N>
void print_factors(const std::vector<GiNaC::ex>& factors, const typename N::context& c) {
    for (std::size_t i = 0; i < factors.size(); ++i) {
        if (i) c.s << N::times;
        factors[i].print(c, product_level);
    }
}

// A product or a lone reciprocal: sign, then numerator over denominator.
template <class N>
void print_term(const GiNaC::ex& m, const typename N::context& c, unsigned level) {
    const Product canonical = product(m);
    GiNaC::numeric k = canonical.coefficient;
    std::vector<GiNaC::ex> numerator, denominator;
    for (const GiNaC::ex& f : canonical.factors) {
        if (symbolic::is_a<GiNaC::power>(f) && symbolic::is_a<GiNaC::numeric>(f.op(1)) && GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative())
            denominator.push_back(GiNaC::pow(f.op(0), -f.op(1)));
        else
            numerator.push_back(f);
    }
    if (level >= product_level) c.s << N::open;
    if (k.is_negative()) {
        c.s << N::negate;
        k = -k;
    }
    if (N::exact && is_fraction(k)) {
        denominator.insert(denominator.begin(), GiNaC::ex(k.denom()));
        k = k.numer();
    }
    const Printer print_numerator = [&] {
        if (!k.is_equal(1) || numerator.empty()) {
            print_number<N>(k, c, product_level);
            if (!numerator.empty()) c.s << N::times;
        }
        print_factors<N>(numerator, c);
    };
    if (denominator.empty()) print_numerator();
    else N::quotient(c, print_numerator, [&] { print_factors<N>(denominator, c); }, denominator.size() > 1);
    if (level >= product_level) c.s << N::close;
}

template <class N>
void print_product(const GiNaC::mul& m, const typename N::context& c, unsigned level) { print_term<N>(m, c, level); }

template <class N>
void print_power(const GiNaC::power& p, const typename N::context& c, unsigned level) {
    const GiNaC::ex base = p.op(0), exponent = p.op(1);
    if (symbolic::is_a<GiNaC::numeric>(exponent) && GiNaC::ex_to<GiNaC::numeric>(exponent).is_negative()) {  // a lone reciprocal
        print_term<N>(p, c, level);
    } else if (exponent.is_equal(GiNaC::numeric(1, 2))) {
        c.s << N::sqrt_open;
        base.print(c, 0);
        c.s << N::sqrt_close;
    } else {
        N::power(base, exponent, c, level);
    }
}

template <class N>
void print_constant(const GiNaC::constant& k, const typename N::context& c, unsigned level) {
    if (N::pi != nullptr && k.is_equal(GiNaC::Pi)) c.s << N::pi;
    else print_number<N>(GiNaC::ex_to<GiNaC::numeric>(GiNaC::ex(k).evalf()), c, level);
}

// GiNaC dispatches printing per (class, context) through a table; this fills the format's entries.
template <class N>
void register_format() {
    using C = typename N::context;
    GiNaC::set_print_func<GiNaC::numeric, C>(print_number<N>);
    GiNaC::set_print_func<GiNaC::constant, C>(print_constant<N>);
    GiNaC::set_print_func<GiNaC::add, C>(print_sum<N>);
    GiNaC::set_print_func<GiNaC::mul, C>(print_product<N>);
    GiNaC::set_print_func<GiNaC::power, C>(print_power<N>);
}

// `e` printed in the context Context(out, extra...).
template <class Context, class... Extra>
std::string printed(const GiNaC::ex& e, const Extra&... extra) {
    std::ostringstream out;
    e.print(Context(out, extra...));
    return out.str();
}

}  // namespace kingen::symbolic::printing
