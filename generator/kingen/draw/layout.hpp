// Where world coordinates land on the page: a view, a scale of a round number of drawing units per metre, and the
// world origin on whole drawing units, chosen so that every position fits a plot of a given size within margins.
#pragma once

#include "kingen/draw/canvas.hpp"
#include "kingen/draw/view.hpp"

#include <Eigen/Core>

#include <initializer_list>
#include <vector>

namespace kingen::draw {

struct Margins {
    double left = 0, right = 0, top = 0, bottom = 0;
};

// The largest number m·10^k ≤ x with m one of `mantissas` (ascending, in [1, 10)); x > 0.
double round_down(double x, std::initializer_list<double> mantissas);

class Layout {
public:
    // The scale fits the positions' extent into `plot_size` drawing units along the longer side (positions all in
    // one spot count as 1 m wide).
    Layout(View view, const std::vector<Eigen::Vector3d>& positions, const Margins& margins, double plot_size);

    View view() const { return view_; }
    double scale() const { return scale_; }  // drawing units per metre
    double width() const { return width_; }
    double height() const { return height_; }
    Vec2 origin() const { return origin_; }  // the page position of the world origin

    Vec2 at(const Eigen::Vector3d& world) const;             // the page position of a world point
    Vec2 direction(const Eigen::Vector3d& world) const;      // a world vector projected, unscaled: (right·d, −up·d)
    double toward_viewer(const Eigen::Vector3d& world) const; // its component out of the page, (right × up)·d

private:
    View view_;
    Basis basis_;
    double scale_ = 1, width_ = 0, height_ = 0;
    Vec2 origin_ = Vec2::Zero();
};

}  // namespace kingen::draw
