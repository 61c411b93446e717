// Draws a frame's triad.
#include "kingen/draw/triad.hpp"

namespace kingen::draw {

void triad(Canvas& canvas, const Layout& layout, const Eigen::Matrix4d& pose, const std::string& frame, int configuration) {
    canvas.begin_group({{"class", "triad"}, {"data-frame", frame}, {"data-configuration", std::to_string(configuration)}});
    const Vec2 origin = layout.at(pose.block<3, 1>(0, 3));
    for (int axis = 0; axis < 3; ++axis) {
        const Vec2 tip = origin + triad_length * layout.direction(pose.block<3, 1>(0, axis));
        canvas.line(origin, tip, {axis_colours[axis], 2, false});
    }
    canvas.end_group();
}

}  // namespace kingen::draw
