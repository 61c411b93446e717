// Contracts products of sines and cosines back into sums of angles, as the lecture writes them:
// c1·c2 − s1·s2 → cos(phi1 + phi2), s1·c2 + c1·s2 → sin(phi1 + phi2), c² + s² → 1.
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace kingen::derive {

// `e` is expanded first; `joints` fix the sign convention of the new angles (see trig.hpp).
GiNaC::ex contract_trig(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& joints);

}  // namespace kingen::derive
