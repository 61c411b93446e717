// A frame's triad: its x, y and z axes drawn from its origin in red, green and blue, a fixed length on the page.
#pragma once

#include "kingen/draw/canvas.hpp"
#include "kingen/draw/layout.hpp"

#include <Eigen/Core>

#include <array>
#include <string>

namespace kingen::draw {

inline constexpr double triad_length = 28;  // drawing units, whatever the scale
inline const std::array<std::string, 3> axis_colours = {"#d62728", "#2ca02c", "#1f77b4"};

// A group <g class="triad" data-frame=F data-configuration=k> of three lines (x, y, z) from the origin.
void triad(Canvas& canvas, const Layout& layout, const Eigen::Matrix4d& pose, const std::string& frame, int configuration);

}  // namespace kingen::draw
