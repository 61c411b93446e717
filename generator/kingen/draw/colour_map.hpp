// The colour scale of maps: viridis (perceptually uniform, readable in grey), quantised to a few levels, and the
// colour bar that explains it.
#pragma once

#include "kingen/draw/canvas.hpp"

#include <string>

namespace kingen::draw {

inline constexpr int colour_levels = 24;

// The level (0 .. colour_levels - 1) of `value` in [0, largest]; largest > 0.
int colour_level(double value, double largest);
// "#rrggbb" of a level.
std::string level_colour(int level);

// A group <g class="colour-bar"> of the levels from `low` to `high` (their labels) at `corner`, `size` big, lowest at the
// bottom, titled.
void colour_bar(Canvas& canvas, const Vec2& corner, const Vec2& size, const std::string& title, const std::string& low,
                const std::string& high);

}  // namespace kingen::draw
