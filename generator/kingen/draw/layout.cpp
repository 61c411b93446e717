// The page layout: bounds of the projected positions, a round scale, the world origin on whole units.
#include "kingen/draw/layout.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace kingen::draw {

double round_down(double x, std::initializer_list<double> mantissas) {
    const double decade = std::pow(10.0, std::floor(std::log10(x)));
    double best = decade;
    for (double m : mantissas)
        if (m * decade <= x * (1 + 1e-12)) best = m * decade;
    return best;
}

Layout::Layout(View view, const std::vector<Eigen::Vector3d>& positions, const Margins& margins, double plot_size)
    : view_(view), basis_(basis(view)) {
    Eigen::Vector2d low = Eigen::Vector2d::Zero(), high = Eigen::Vector2d::Zero();  // the world origin is always shown
    for (const Eigen::Vector3d& p : positions) {
        const Eigen::Vector2d uv(basis_.right.dot(p), basis_.up.dot(p));
        low = low.cwiseMin(uv);
        high = high.cwiseMax(uv);
    }
    double extent = (high - low).maxCoeff();
    if (!(extent > 1e-9)) extent = 1;
    scale_ = round_down(plot_size / extent, {1, 2, 2.5, 5});
    origin_ = Vec2(std::round(margins.left - scale_ * low.x()), std::round(margins.top + scale_ * high.y()));
    width_ = std::ceil(margins.left + margins.right + scale_ * (high.x() - low.x()));
    height_ = std::ceil(margins.top + margins.bottom + scale_ * (high.y() - low.y()));
}

Vec2 Layout::at(const Eigen::Vector3d& world) const { return origin_ + scale_ * direction(world); }

Vec2 Layout::direction(const Eigen::Vector3d& world) const { return Vec2(basis_.right.dot(world), -basis_.up.dot(world)); }

double Layout::toward_viewer(const Eigen::Vector3d& world) const { return basis_.right.cross(basis_.up).dot(world); }

}  // namespace kingen::draw
