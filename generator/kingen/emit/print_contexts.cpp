// kingen's code and LaTeX print contexts: their hook sets for the printing all formats share
// (symbolic/stable_printing.hpp), and what only code contexts print.
#include "kingen/emit/print_contexts.hpp"

#include "kingen/symbolic/is_a.hpp"
#include "kingen/symbolic/stable_printing.hpp"

#include <fmt/format.h>

namespace kingen::emit {

// GiNaC finds a context's parent by the name given here, so it must be unqualified.
using GiNaC::print_csrc_double;
using GiNaC::print_latex;
GINAC_IMPLEMENT_PRINT_CONTEXT(print_tex, print_latex)
GINAC_IMPLEMENT_PRINT_CONTEXT(print_cpp, print_csrc_double)
GINAC_IMPLEMENT_PRINT_CONTEXT(print_c, print_cpp)

print_tex::print_tex() : GiNaC::print_latex(std::cout) {}
print_tex::print_tex(std::ostream& os) : GiNaC::print_latex(os) {}
print_cpp::print_cpp() : GiNaC::print_csrc_double(std::cout) {}
print_cpp::print_cpp(std::ostream& os, const Names& n) : GiNaC::print_csrc_double(os), names(&n) {}
print_c::print_c() = default;
print_c::print_c(std::ostream& os, const Names& n) : print_cpp(os, n) {}

std::string double_literal(double value) {
    std::string s = shortest(value);
    if (s.find_first_of(".eni") == std::string::npos) s += ".0";  // neither 1.5, 1e-05, nan nor inf
    return s;
}

namespace {

using namespace symbolic::printing;

// ---- Each format's hook set (see symbolic/stable_printing.hpp) ----

// C and C++ have no power operator: small integer powers multiplied out (exact, and cheaper than pow), others pow().
// x^2 as x*x, parenthesised inside a product (a*(x*x) is not a*x*x in floating point), not in a sum.
void power_call(const GiNaC::ex& base, const GiNaC::ex& exponent, const GiNaC::print_context& c, unsigned level) {
    if (symbolic::is_a<GiNaC::numeric>(exponent) && exponent.info(GiNaC::info_flags::integer) &&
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

// LaTeX: l_{1} \cos(\varphi_{1}), \frac{3 x}{4}, \sqrt{a}, a^{2}, \pi.
struct TexNotation : Punctuation {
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
struct CppNotation : Punctuation {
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

// GiNaC dispatches printing per (class, context) through a table filled once, here (plain text's in
// symbolic/print_text.cpp). A context without an entry uses its parent's: print_c takes symbols and relationals
// from print_cpp, select (symbolic/select.cpp) from print_csrc.
const bool registered = [] {
    register_format<TexNotation>();
    register_format<CppNotation>();
    register_format<CNotation>();
    GiNaC::set_print_func<GiNaC::symbol, print_cpp>(print_cpp_symbol);
    GiNaC::set_print_func<GiNaC::relational, print_cpp>(print_cpp_relational);
    return true;
}();

// Exact constants (pi/2, sqrt(2)/2) become doubles only now, after all folding is done.
template <class Context>
std::string code(const GiNaC::ex& e, const print_cpp::Names& names) { return printed<Context>(e.evalf(), names); }

}  // namespace

std::string to_tex(const GiNaC::ex& e) { return printed<print_tex>(e); }
std::string to_cpp(const GiNaC::ex& e, const print_cpp::Names& names) { return code<print_cpp>(e, names); }
std::string to_c(const GiNaC::ex& e, const print_cpp::Names& names) { return code<print_c>(e, names); }

}  // namespace kingen::emit
