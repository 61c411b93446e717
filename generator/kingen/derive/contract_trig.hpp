// Contracts products of sines and cosines back into sums of angles, as the lecture writes them:
// c1·c2 − s1·s2 → cos(phi1 + phi2), s1·c2 + c1·s2 → sin(phi1 + phi2), c² + s² → 1.
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace kingen::derive {

// `e` is expanded first; `joints` fix the sign convention of the new angles (see trig.hpp).
GiNaC::ex contract_trig(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& joints);

// contract_trig, or contract_trig after sin² = 1 − cos², whichever has fewer terms:
// c1⁴ + 2·c1²·s1² + s1⁴ becomes 1, while l·s1² stays as it is.
GiNaC::ex simplify_trig(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& joints);

}  // namespace kingen::derive
