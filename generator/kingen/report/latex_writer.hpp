// The report as a LaTeX document: the same sections, drawings as TikZ pictures, formulas in amsmath's bmatrix
// (as kingen print --format latex writes them), each shrunk to the line width where wider.
#pragma once

#include "kingen/report/report.hpp"

#include <string>

namespace kingen::report {

std::string to_latex(const Report& report);

}  // namespace kingen::report
