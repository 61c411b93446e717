// Text as XML character data or attribute value (SVG, HTML, MathML): markup characters escaped, and what XML 1.0
// cannot hold (control characters, bytes that are not UTF-8) replaced by '?'.
#pragma once

#include <string>

namespace kingen::emit {

std::string xml_text(const std::string& text);

}  // namespace kingen::emit
