// Walks a chain of elementary motions and keeps the pose so far, one bound expression per matrix entry.
// Consecutive rotations about one axis are merged before cos/sin are taken (the lecture's c12 forms).
// It also records each motion in world coordinates, which is all that Jacobians need.
#pragma once

#include "kingen/derive/sink.hpp"
#include "kingen/model/affine.hpp"
#include "kingen/model/model.hpp"

#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace kingen::derive {

using Vec3 = std::array<GiNaC::ex, 3>;
using Mat3 = std::array<Vec3, 3>;  // [row][column]

struct Pose {
    Mat3 R;
    Vec3 p;

    static Pose identity();
};

// One motion as seen from the world: a rotation about `axis` through the current origin, or a
// translation by `increment` = amount·axis.
struct Event {
    model::Motion::Kind kind;
    Vec3 axis;                                    // world direction of the motion's axis
    GiNaC::ex amount;                             // angle or distance
    Vec3 increment;                               // translations: the change of the origin
    std::vector<std::pair<int, GiNaC::ex>> rates; // (joint, coefficient): d amount / dt = Σ coefficient·q̇
};

class ChainWalker {
public:
    // `joints` in spec order: event rates refer to joints by index into it. The walk begins at `start`.
    ChainWalker(Sink& sink, std::vector<GiNaC::symbol> joints, const Pose& start = Pose::identity());

    void apply(const model::Motion& motion);
    void apply_all(const std::vector<model::Motion>& motions);
    // The pose of the frame reached so far, relative to where the walk began.
    Pose pose();
    // The origin of the frame reached so far.
    const Vec3& position() const { return p_; }
    // Column k of the current rotation (the current frame's k-th axis).
    Vec3 axis(int k);
    // Every translation, and every rotation driven by a joint, in chain order.
    const std::vector<Event>& events() const { return events_; }

private:
    void rotate(const model::Motion& m);
    void translate(const model::Motion& m);
    std::vector<std::pair<int, GiNaC::ex>> rates(const GiNaC::ex& amount) const;
    Vec3 in_world(const Vec3& local);  // current rotation × local vector

    Sink& sink_;
    model::JointSymbols joints_;
    Mat3 base_;                       // rotation before the current run
    std::optional<Vec3> run_axis_;    // axis of the run of parallel rotations, if one is open
    GiNaC::ex run_angle_;
    std::array<std::optional<Vec3>, 3> columns_;  // cached columns of base_ · R(run)
    Vec3 p_;
    std::vector<Event> events_;
};

}  // namespace kingen::derive
