// A canvas as an SVG document: plain text, the same in every run.
#pragma once

#include "kingen/draw/canvas.hpp"

#include <string>

namespace kingen::draw {

// A standalone <svg> element (a file of its own, or inline in HTML), white background, titled `title`.
std::string to_svg(const Canvas& canvas, const std::string& title);

}  // namespace kingen::draw
