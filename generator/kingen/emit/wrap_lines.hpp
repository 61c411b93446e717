// Keeps generated lines within a width: a longer line breaks at its outermost ", ", " + ", " - ", " ? " or " : ",
// the continuation indented four spaces past the line's own indent; a comment at a space, going on as a comment.
#pragma once

#include <cstddef>
#include <string>

namespace kingen::emit {

inline constexpr std::size_t line_width = 120;

// `text` may hold several lines; each is wrapped on its own. Lines without a break point stay as they are.
std::string wrap_lines(const std::string& text, std::size_t width = line_width);

}  // namespace kingen::emit
