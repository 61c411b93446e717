// The symbols in which kingen writes orientations: a rotation's entries R11 ... R33 (its inverse formulas are in
// them) and a parametrisation's angles phi, theta, psi, roll, ... (with their TeX names \varphi, \theta, ...).
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace kingen::emit {

GiNaC::matrix rotation_entries();                      // R(i, j) = R<i+1><j+1>, TeX R_{<i+1><j+1>}
GiNaC::symbol angle_symbol(const std::string& name);  // a component name of derive::components

}  // namespace kingen::emit
