// The MathML print context (presentation markup, for HTML): l_1 cos(φ_1) as <msub><mi>l</mi><mn>1</mn></msub>
// <mo>&#x2062;</mo><mrow><mi>cos</mi>..., in the same stable term order and exact numbers as text and LaTeX.
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace kingen::emit {

// Symbols: a name's trailing digits become a subscript and a Greek letter's name its letter (phi1: φ_1, R23: R_23,
// theta: θ); cos, sin, atan2, ...: <mi>cos</mi><mo>&#x2061;</mo> and the arguments in parentheses, comma-separated;
// products: invisible times (&#x2062;); fractions, square roots and powers: <mfrac>, <msqrt>, <msup>.
class print_mathml : public GiNaC::print_dflt {
    GINAC_DECLARE_PRINT_CONTEXT(print_mathml, GiNaC::print_dflt)
public:
    explicit print_mathml(std::ostream& os);
};

// The markup of `e`, to stand inside a <math> element.
std::string to_mathml(const GiNaC::ex& e);

// A name as an identifier: "phi1" -> <msub><mi>φ</mi><mn>1</mn></msub>.
std::string mathml_identifier(const std::string& name);

}  // namespace kingen::emit
