// The MathML hook set for the shared printing (symbolic/stable_printing.hpp), and MathML's symbols and function calls.
#include "kingen/emit/mathml_context.hpp"

#include "kingen/emit/xml_text.hpp"
#include "kingen/symbolic/stable_printing.hpp"

#include <fmt/format.h>

#include <array>
#include <cctype>
#include <map>
#include <utility>

namespace kingen::emit {

// GiNaC finds a context's parent by the name given here, so it must be unqualified.
using GiNaC::print_dflt;
GINAC_IMPLEMENT_PRINT_CONTEXT(print_mathml, print_dflt)

print_mathml::print_mathml() : GiNaC::print_dflt(std::cout) {}
print_mathml::print_mathml(std::ostream& os) : GiNaC::print_dflt(os) {}

namespace {

using namespace symbolic::printing;

const char* const function_application = "<mo>&#x2061;</mo>";

struct MathmlNotation {
    using context = print_mathml;
    static constexpr bool exact = true;
    static constexpr const char *open = "<mo>(</mo>", *close = "<mo>)</mo>", *plus = "<mo>+</mo>", *minus = "<mo>-</mo>",
                                *negate = "<mo>-</mo>";
    // A number's spelling (digits, or a fraction's markup), a leading '-' made an operator.
    static std::string number(const std::string& spelling) {
        const bool negative = spelling.front() == '-';
        const std::string body = negative ? spelling.substr(1) : spelling;
        const std::string markup = body.front() == '<' ? body : "<mn>" + body + "</mn>";
        return negative ? "<mrow><mo>-</mo>" + markup + "</mrow>" : markup;
    }
    static std::string fraction(const GiNaC::numeric& n) {
        return fmt::format("{}<mfrac><mn>{}</mn><mn>{}</mn></mfrac>", n.is_negative() ? "-" : "", abs(n.numer()).to_long(),
                           n.denom().to_long());
    }
    static constexpr const char* times = "<mo>&#x2062;</mo>";
    static void quotient(const GiNaC::print_context& c, const Printer& n, const Printer& d, bool) {
        c.s << "<mfrac><mrow>";
        n();
        c.s << "</mrow><mrow>";
        d();
        c.s << "</mrow></mfrac>";
    }
    static constexpr const char *sqrt_open = "<msqrt>", *sqrt_close = "</msqrt>";
    static void power(const GiNaC::ex& b, const GiNaC::ex& e, const GiNaC::print_context& c, unsigned) {
        c.s << "<msup><mrow>";
        b.print(c, power_level);
        c.s << "</mrow><mrow>";
        e.print(c, 0);
        c.s << "</mrow></msup>";
    }
    static constexpr const char* pi = "<mi>&#x3c0;</mi>";
};

const std::map<std::string, std::string>& greek_letters() {
    static const std::map<std::string, std::string> letters = {
        {"alpha", "&#x3b1;"}, {"beta", "&#x3b2;"},  {"gamma", "&#x3b3;"},   {"delta", "&#x3b4;"}, {"epsilon", "&#x3b5;"},
        {"zeta", "&#x3b6;"},  {"eta", "&#x3b7;"},   {"theta", "&#x3b8;"},   {"iota", "&#x3b9;"},  {"kappa", "&#x3ba;"},
        {"lambda", "&#x3bb;"}, {"mu", "&#x3bc;"},   {"nu", "&#x3bd;"},      {"xi", "&#x3be;"},    {"pi", "&#x3c0;"},
        {"rho", "&#x3c1;"},   {"sigma", "&#x3c3;"}, {"tau", "&#x3c4;"},     {"upsilon", "&#x3c5;"}, {"phi", "&#x3c6;"},
        {"chi", "&#x3c7;"},   {"psi", "&#x3c8;"},   {"omega", "&#x3c9;"},   {"Gamma", "&#x393;"}, {"Delta", "&#x394;"},
        {"Theta", "&#x398;"}, {"Lambda", "&#x39b;"}, {"Xi", "&#x39e;"},     {"Pi", "&#x3a0;"},    {"Sigma", "&#x3a3;"},
        {"Upsilon", "&#x3a5;"}, {"Phi", "&#x3a6;"}, {"Psi", "&#x3a8;"},     {"Omega", "&#x3a9;"}};
    return letters;
}

void print_symbol(const GiNaC::symbol& s, const print_mathml& c, unsigned) { c.s << mathml_identifier(s.get_name()); }

// name(arguments) as MathML.
void call(const char* name, std::initializer_list<GiNaC::ex> arguments, const GiNaC::print_context& c) {
    c.s << "<mrow><mi>" << name << "</mi>" << function_application << "<mrow><mo>(</mo>";
    bool first = true;
    for (const GiNaC::ex& a : arguments) {
        if (!first) c.s << "<mo>,</mo>";
        a.print(c, 0);
        first = false;
    }
    c.s << "<mo>)</mo></mrow></mrow>";
}

// GiNaC dispatches a function's printing through a per-function table in its registry, which only a subclass of
// GiNaC::function reaches; the functions' own declarations fill it for GiNaC's contexts, this for MathML.
struct FunctionRegistry : GiNaC::function {
    using GiNaC::function::registered_functions;
};

constexpr std::array<const char*, 9> unary = {"sin", "cos", "tan", "asin", "acos", "atan", "exp", "log", "abs"};

template <std::size_t I>
void unary_call(const GiNaC::ex& a, const GiNaC::print_context& c) { call(unary[I], {a}, c); }

void atan2_call(const GiNaC::ex& y, const GiNaC::ex& x, const GiNaC::print_context& c) { call("atan2", {y, x}, c); }

template <std::size_t... I>
void register_functions(std::index_sequence<I...>) {
    std::vector<GiNaC::function_options>& registry = FunctionRegistry::registered_functions();
    (registry[GiNaC::function::find_function(unary[I], 1)].print_func<print_mathml>(&unary_call<I>), ...);
    registry[GiNaC::function::find_function("atan2", 2)].print_func<print_mathml>(&atan2_call);
}

const bool registered = [] {
    register_format<MathmlNotation>();
    GiNaC::set_print_func<GiNaC::symbol, print_mathml>(print_symbol);
    register_functions(std::make_index_sequence<unary.size()>());
    return true;
}();

}  // namespace

std::string mathml_identifier(const std::string& name) {
    std::size_t split = name.size();
    while (split > 0 && std::isdigit(static_cast<unsigned char>(name[split - 1]))) --split;
    const std::string base = name.substr(0, split), index = name.substr(split);
    const auto letter = greek_letters().find(base);
    const std::string mi = "<mi>" + (letter != greek_letters().end() ? letter->second : xml_text(base)) + "</mi>";
    if (base.empty()) return "<mn>" + index + "</mn>";
    return index.empty() ? mi : "<msub>" + mi + "<mn>" + index + "</mn></msub>";
}

std::string to_mathml(const GiNaC::ex& e) { return printed<print_mathml>(e); }

}  // namespace kingen::emit
