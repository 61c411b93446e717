// The plain text format's hook set for the shared printing (symbolic/stable_printing.hpp).
#include "kingen/symbolic/print_text.hpp"

#include "kingen/symbolic/stable_printing.hpp"

#include <fmt/format.h>

namespace kingen::symbolic {

// GiNaC finds a context's parent by the name given here, so it must be unqualified.
using GiNaC::print_dflt;
GINAC_IMPLEMENT_PRINT_CONTEXT(print_text, print_dflt)

print_text::print_text() : GiNaC::print_dflt(std::cout) {}
print_text::print_text(std::ostream& os) : GiNaC::print_dflt(os) {}

namespace {

struct TextNotation : printing::Punctuation {
    using context = print_text;
    static constexpr bool exact = true;
    static std::string fraction(const GiNaC::numeric& n) { return fmt::format("{}/{}", n.numer().to_long(), n.denom().to_long()); }
    static constexpr const char* times = "*";
    static constexpr auto quotient = printing::slash;
    static constexpr const char *sqrt_open = "sqrt(", *sqrt_close = ")";
    static void power(const GiNaC::ex& b, const GiNaC::ex& e, const GiNaC::print_context& c, unsigned level) {
        printing::superscript(b, e, c, level, "^", "", printing::power_level);
    }
    static constexpr const char* pi = "pi";
};

const bool registered = [] {
    printing::register_format<TextNotation>();
    return true;
}();

}  // namespace

std::string to_text(const GiNaC::ex& e) { return printing::printed<print_text>(e); }

std::string shortest(double value) { return fmt::format("{}", value); }

}  // namespace kingen::symbolic
