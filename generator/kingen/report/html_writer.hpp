// The report as one self-contained HTML page: inline CSS, inline SVG drawings, formulas as MathML (which Chromium
// and Firefox render natively), no script and nothing fetched. It is also well-formed XML.
#pragma once

#include "kingen/report/report.hpp"

#include <string>

namespace kingen::report {

// Each formula is a <math display="block" class=KIND data-...> element.
std::string to_html(const Report& report);

}  // namespace kingen::report
