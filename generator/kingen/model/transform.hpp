// Turns a transform text such as "Tz(h) Rz(phi1)" into elementary motions (moving axes, left to right).
#pragma once

#include "kingen/model/expression.hpp"
#include "kingen/model/model.hpp"

#include <vector>

namespace kingen::model {

Motion rotation(int axis, const GiNaC::ex& angle, const Location& where);       // axis 0, 1, 2 = x, y, z
Motion translation(int axis, const GiNaC::ex& distance, const Location& where);

// Standard DH: Rz(theta) Tz(d) Tx(a) Rx(alpha).
std::vector<Motion> dh(const GiNaC::ex& theta, const GiNaC::ex& d, const GiNaC::ex& a, const GiNaC::ex& alpha,
                       const Location& where);
// Modified (Craig) DH: Rx(alpha) Tx(a) Rz(theta) Tz(d).
std::vector<Motion> mdh(const GiNaC::ex& alpha, const GiNaC::ex& a, const GiNaC::ex& theta, const GiNaC::ex& d,
                        const Location& where);

// Parses a product of Rx Ry Rz Tx Ty Tz T Rot Tu RPY DH MDH factors; an empty text is the identity.
std::vector<Motion> parse_transform(const spec::Text& text, const ExpressionParser& expressions);

}  // namespace kingen::model
