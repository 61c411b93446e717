// Walks a chain of elementary motions and keeps the pose so far, one bound expression per matrix entry.
// Consecutive rotations about one axis are merged before cos/sin are taken (the lecture's c12 forms).
#pragma once

#include "kingen/derive/sink.hpp"
#include "kingen/model/model.hpp"

#include <array>
#include <optional>

namespace kingen::derive {

using Vec3 = std::array<GiNaC::ex, 3>;
using Mat3 = std::array<Vec3, 3>;  // [row][column]

struct Pose {
    Mat3 R;
    Vec3 p;
};

class ChainWalker {
public:
    explicit ChainWalker(Sink& sink);

    void apply(const model::Motion& motion);
    void apply_all(const std::vector<model::Motion>& motions);
    // The pose of the frame reached so far, relative to where the walk began.
    Pose pose();
    // The origin of the frame reached so far.
    const Vec3& position() const { return p_; }
    // Column k of the current rotation (the current frame's k-th axis).
    Vec3 axis(int k);

private:
    void rotate(const Vec3& axis, const GiNaC::ex& angle);
    void translate(const Vec3& axis, const GiNaC::ex& distance);

    Sink& sink_;
    Mat3 base_;                       // rotation before the current run
    std::optional<Vec3> run_axis_;    // axis of the run of parallel rotations, if one is open
    GiNaC::ex run_angle_;
    std::array<std::optional<Vec3>, 3> columns_;  // cached columns of base_ · R(run)
    Vec3 p_;
};

}  // namespace kingen::derive
