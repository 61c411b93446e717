// kingen's print contexts: the printing of numbers, sums, products and powers written once, asking each
// format's hook set for what the formats write differently.
#include "kingen/emit/print_contexts.hpp"

#include "kingen/symbolic/stable_order.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <sstream>

namespace kingen::emit {

// GiNaC finds a context's parent by the name given here, so it must be unqualified.
using GiNaC::print_csrc_double;
using GiNaC::print_dflt;
using GiNaC::print_latex;
GINAC_IMPLEMENT_PRINT_CONTEXT(print_text, print_dflt)
GINAC_IMPLEMENT_PRINT_CONTEXT(print_tex, print_latex)
GINAC_IMPLEMENT_PRINT_CONTEXT(print_cpp, print_csrc_double)
GINAC_IMPLEMENT_PRINT_CONTEXT(print_c, print_cpp)

print_text::print_text() : GiNaC::print_dflt(std::cout) {}
print_text::print_text(std::ostream& os) : GiNaC::print_dflt(os) {}
print_tex::print_tex() : GiNaC::print_latex(std::cout) {}
print_tex::print_tex(std::ostream& os) : GiNaC::print_latex(os) {}
print_cpp::print_cpp() : GiNaC::print_csrc_double(std::cout) {}
print_cpp::print_cpp(std::ostream& os, const Names& n) : GiNaC::print_csrc_double(os), names(&n) {}
print_c::print_c() = default;
print_c::print_c(std::ostream& os, const Names& n) : print_cpp(os, n) {}

std::string shortest(double value) { return fmt::format("{}", value); }

std::string double_literal(double value) {
    std::string s = shortest(value);
    if (s.find_first_of(".eni") == std::string::npos) s += ".0";  // neither 1.5, 1e-05, nan nor inf
    return s;
}

namespace {

// GiNaC's precedences: a sum inside a product or power needs parentheses, a product inside a power too.
constexpr unsigned sum_level = 40, product_level = 50, power_level = 60;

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

// A number that exact formats write as a fraction: 1/3, not 0.333...
bool is_fraction(const GiNaC::numeric& n) { return n.is_rational() && !n.is_integer() && finite_decimal(n).empty(); }

// ---- What the formats write alike, used by their hook sets ----

using Printer = std::function<void()>;

// numerator/denominator, the denominator in parentheses when it is a product.
void slash(const GiNaC::print_context& c, const Printer& numerator, const Printer& denominator, bool product) {
    numerator();
    c.s << '/';
    if (product) c.s << '(';
    denominator();
    if (product) c.s << ')';
}

// base^exponent, in parentheses inside another power.
void superscript(const GiNaC::ex& base, const GiNaC::ex& exponent, const GiNaC::print_context& c, unsigned level,
                 const char* open, const char* close, unsigned exponent_level) {
    if (level >= power_level) c.s << '(';
    base.print(c, power_level);
    c.s << open;
    exponent.print(c, exponent_level);
    c.s << close;
    if (level >= power_level) c.s << ')';
}

// C and C++ have no power operator: small integer powers multiplied out (exact, and cheaper than pow), others pow().
// x^2 as x*x, parenthesised inside a product (a*(x*x) is not a*x*x in floating point), not in a sum.
void power_call(const GiNaC::ex& base, const GiNaC::ex& exponent, const GiNaC::print_context& c, unsigned level) {
    if (GiNaC::is_a<GiNaC::numeric>(exponent) && exponent.info(GiNaC::info_flags::integer) &&
        GiNaC::ex_to<GiNaC::numeric>(exponent) <= 4) {
        const bool parenthesise = level >= product_level;
        if (parenthesise) c.s << '(';
        for (long i = 0; i < GiNaC::ex_to<GiNaC::numeric>(exponent).to_long(); ++i) {
            if (i) c.s << '*';
            base.print(c, product_level);
        }
        if (parenthesise) c.s << ')';
    } else {
        c.s << "pow(";
        base.print(c, 0);
        c.s << ", ";
        exponent.print(c, 0);
        c.s << ')';
    }
}

// ---- Each format's hook set: what it writes its own way ----
// context                 the print context the hooks are for
// exact                   numbers exactly (3/4, 0.425; a term's fraction moves to its denominator: 3*x/4), a
//                         fraction as fraction(n); or every number as the double literal(value)
// times                   the product operator
// quotient(c, n, d, p)    numerator n over denominator d (p: d is a product)
// sqrt_open, sqrt_close   around a square root's argument
// power(b, e, c, level)   b^e for exponents other than 1/2 and negative numbers (those are sqrt and quotients)
// pi                      pi's name, or nullptr to write its value

// Plain text in the lecture's notation: l1*cos(phi1), 3*x/4, a/(b*c), sqrt(a), a^2, pi.
struct TextNotation {
    using context = print_text;
    static constexpr bool exact = true;
    static std::string fraction(const GiNaC::numeric& n) { return fmt::format("{}/{}", n.numer().to_long(), n.denom().to_long()); }
    static constexpr const char* times = "*";
    static constexpr auto quotient = slash;
    static constexpr const char *sqrt_open = "sqrt(", *sqrt_close = ")";
    static void power(const GiNaC::ex& b, const GiNaC::ex& e, const GiNaC::print_context& c, unsigned level) {
        superscript(b, e, c, level, "^", "", power_level);
    }
    static constexpr const char* pi = "pi";
};

// LaTeX: l_{1} \cos(\varphi_{1}), \frac{3 x}{4}, \sqrt{a}, a^{2}, \pi.
struct TexNotation {
    using context = print_tex;
    static constexpr bool exact = true;
    static std::string fraction(const GiNaC::numeric& n) {
        return fmt::format("{}\\frac{{{}}}{{{}}}", n.is_negative() ? "-" : "", abs(n.numer()).to_long(), n.denom().to_long());
    }
    static constexpr const char* times = " ";
    static void quotient(const GiNaC::print_context& c, const Printer& n, const Printer& d, bool) {
        c.s << "\\frac{";
        n();
        c.s << "}{";
        d();
        c.s << '}';
    }
    static constexpr const char *sqrt_open = "\\sqrt{", *sqrt_close = "}";
    static void power(const GiNaC::ex& b, const GiNaC::ex& e, const GiNaC::print_context& c, unsigned level) {
        superscript(b, e, c, level, "^{", "}", 0);
    }
    static constexpr const char* pi = "\\pi";
};

// C++ for a scalar type S: numbers as S(literal), so that they take the kernel's type.
struct CppNotation {
    using context = print_cpp;
    static constexpr bool exact = false;
    static std::string literal(double value) { return "S(" + shortest(value) + ")"; }
    static constexpr const char* times = "*";
    static constexpr auto quotient = slash;
    static constexpr const char *sqrt_open = "sqrt(", *sqrt_close = ")";
    static constexpr auto power = power_call;
    static constexpr const char* pi = nullptr;
};

// C99: C++'s hooks but for the literals, which must read as doubles ("2.0", not "2").
struct CNotation : CppNotation {
    using context = print_c;
    static std::string literal(double value) { return double_literal(value); }
};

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
    const std::string s = spelling<N>(n);
    const bool parenthesise = level > sum_level && s.front() == '-';  // a*(-2), not a*-2
    c.s << (parenthesise ? "(" : "") << s << (parenthesise ? ")" : "");
}

template <class N>
void print_sum(const GiNaC::add& a, const typename N::context& c, unsigned level) {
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
    if (level >= product_level) c.s << ')';
}

template <class N>
void print_product(const GiNaC::mul& m, const typename N::context& c, unsigned level) { print_term<N>(m, c, level); }

template <class N>
void print_power(const GiNaC::power& p, const typename N::context& c, unsigned level) {
    const GiNaC::ex base = p.op(0), exponent = p.op(1);
    if (GiNaC::is_a<GiNaC::numeric>(exponent) && GiNaC::ex_to<GiNaC::numeric>(exponent).is_negative()) {  // a lone reciprocal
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

template <class N>
void register_format() {
    using C = typename N::context;
    GiNaC::set_print_func<GiNaC::numeric, C>(print_number<N>);
    GiNaC::set_print_func<GiNaC::constant, C>(print_constant<N>);
    GiNaC::set_print_func<GiNaC::add, C>(print_sum<N>);
    GiNaC::set_print_func<GiNaC::mul, C>(print_product<N>);
    GiNaC::set_print_func<GiNaC::power, C>(print_power<N>);
}

// ---- What only code contexts print: renamed symbols and relationals ----

void print_cpp_symbol(const GiNaC::symbol& s, const print_cpp& c, unsigned) {
    const auto found = c.names->find(s);
    c.s << (found != c.names->end() ? found->second : s.get_name());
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

// Parenthesised inside an expression; alone (a select's condition, a flag) it needs none.
void print_cpp_relational(const GiNaC::relational& r, const print_cpp& c, unsigned level) {
    if (level > 0) c.s << '(';
    r.lhs().print(c, sum_level);
    c.s << relation(r);
    r.rhs().print(c, sum_level);
    if (level > 0) c.s << ')';
}

// GiNaC dispatches printing per (class, context) through a table filled once, here. A context without an entry
// uses its parent's: print_c takes symbols and relationals from print_cpp, select (symbolic/select.cpp) from
// print_csrc.
const bool registered = [] {
    register_format<TextNotation>();
    register_format<TexNotation>();
    register_format<CppNotation>();
    register_format<CNotation>();
    GiNaC::set_print_func<GiNaC::symbol, print_cpp>(print_cpp_symbol);
    GiNaC::set_print_func<GiNaC::relational, print_cpp>(print_cpp_relational);
    return true;
}();

template <class Context, class... Names>
std::string printed(const GiNaC::ex& e, const Names&... names) {
    std::ostringstream out;
    e.print(Context(out, names...));
    return out.str();
}

// Exact constants (pi/2, sqrt(2)/2) become doubles only now, after all folding is done.
template <class Context>
std::string code(const GiNaC::ex& e, const print_cpp::Names& names) { return printed<Context>(e.evalf(), names); }

}  // namespace

std::string to_text(const GiNaC::ex& e) { return printed<print_text>(e); }
std::string to_tex(const GiNaC::ex& e) { return printed<print_tex>(e); }
std::string to_cpp(const GiNaC::ex& e, const print_cpp::Names& names) { return code<print_cpp>(e, names); }
std::string to_c(const GiNaC::ex& e, const print_cpp::Names& names) { return code<print_c>(e, names); }

}  // namespace kingen::emit
