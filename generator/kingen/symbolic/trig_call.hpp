// Whether an expression is a call of cos or sin: the one test every stage uses to find trig values.
#pragma once

#include <ginac/ginac.h>

namespace kingen::symbolic {

inline bool is_cos(const GiNaC::ex& e) { return GiNaC::is_the_function<GiNaC::cos_SERIAL>(e); }
inline bool is_sin(const GiNaC::ex& e) { return GiNaC::is_the_function<GiNaC::sin_SERIAL>(e); }
inline bool is_trig(const GiNaC::ex& e) { return is_cos(e) || is_sin(e); }

}  // namespace kingen::symbolic
