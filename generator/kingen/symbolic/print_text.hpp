// Plain text of expressions in the lecture's notation, terms and factors in stable order: what kingen prints
// and what its diagnostics quote, the same in every run.
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace kingen::symbolic {

// l1*cos(phi1) + l2*cos(phi1 + phi2), 3*x/4, a/(b*c), sqrt(a), a^2, pi.
class print_text : public GiNaC::print_dflt {
    GINAC_DECLARE_PRINT_CONTEXT(print_text, GiNaC::print_dflt)
public:
    explicit print_text(std::ostream& os);
};

std::string to_text(const GiNaC::ex& e);

// The shortest decimal that reads back as the same double ("0.425", "2", "1e-05").
std::string shortest(double value);

}  // namespace kingen::symbolic
