// The scale bar: a round length in metres (1, 2 or 5 × 10^k) drawn at the page's scale and labelled.
#pragma once

#include "kingen/draw/canvas.hpp"
#include "kingen/draw/layout.hpp"

namespace kingen::draw {

// A group <g class="scale-bar" data-length="L"> (L in metres) whose first line, from `start` to the right, is L
// metres long on the page; at most `longest` drawing units.
void scale_bar(Canvas& canvas, const Layout& layout, const Vec2& start, double longest = 150);

}  // namespace kingen::draw
