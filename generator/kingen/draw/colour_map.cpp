// Viridis by linear interpolation between nine of its stops (matplotlib's table, every 32nd entry).
#include "kingen/draw/colour_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace kingen::draw {
namespace {

constexpr std::array<std::array<double, 3>, 9> stops = {{{0.267, 0.005, 0.329}, {0.283, 0.141, 0.458}, {0.254, 0.265, 0.530},
                                                          {0.207, 0.372, 0.553}, {0.164, 0.471, 0.558}, {0.128, 0.567, 0.551},
                                                          {0.135, 0.659, 0.518}, {0.267, 0.749, 0.441}, {0.993, 0.906, 0.144}}};

}  // namespace

int colour_level(double value, double largest) {
    return std::clamp(static_cast<int>(std::floor(value / largest * colour_levels)), 0, colour_levels - 1);
}

std::string level_colour(int level) {
    const double t = (level + 0.5) / colour_levels * (stops.size() - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(t), stops.size() - 2);
    const double f = t - static_cast<double>(i);
    std::array<int, 3> rgb{};
    for (std::size_t c = 0; c < 3; ++c) rgb[c] = static_cast<int>(std::lround(255 * ((1 - f) * stops[i][c] + f * stops[i + 1][c])));
    return fmt::format("#{:02x}{:02x}{:02x}", rgb[0], rgb[1], rgb[2]);
}

void colour_bar(Canvas& canvas, const Vec2& corner, const Vec2& size, const std::string& title, const std::string& low,
                const std::string& high) {
    canvas.begin_group({{"class", "colour-bar"}});
    const double step = size.y() / colour_levels;
    for (int level = 0; level < colour_levels; ++level)
        canvas.rect(corner + Vec2(0, size.y() - (level + 1) * step), Vec2(size.x(), step), level_colour(level));
    canvas.text(corner + Vec2(size.x() + 5, size.y()), low, 11);
    canvas.text(corner + Vec2(size.x() + 5, 9), high, 11);
    canvas.text(corner - Vec2(0, 8), title, 11);
    canvas.end_group();
}

}  // namespace kingen::draw
