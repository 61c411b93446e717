// Forward-mode differentiation of a straight-line program: each temporary's derivative is one more bound
// temporary, so the cost is linear in the program (GiNaC's diff only ever sees one small right-hand side).
#pragma once

#include "kingen/derive/program.hpp"

#include <vector>

namespace kingen::derive {

// The derivatives of `values` (operands of `program`) along `seed`: d/dε of everything when each seeded
// symbol s moves as s + ε·seed[s]. Seeding one joint with 1 gives a Jacobian column; seeding every joint
// with its velocity gives the time derivative.
std::vector<GiNaC::ex> directional_derivative(Program& program, const std::vector<GiNaC::ex>& values,
                                              const GiNaC::exmap& seed);

}  // namespace kingen::derive
