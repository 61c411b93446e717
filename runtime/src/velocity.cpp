// Velocities by the lecture's composition rules, frame by frame and within a frame motion by motion.
#include "kingen/rt/velocity.hpp"

#include "kingen/rt/rotation.hpp"

#include <Eigen/Geometry>  // cross

#include <cassert>

namespace kingen::rt {

namespace {

// Frame b relative to frame a, in a's coordinates: pose R_a^b, d_a^b and velocities omega_ab^a, ddot_a^b.
struct Relative {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d d = Eigen::Vector3d::Zero(), omega = Eigen::Vector3d::Zero(), d_dot = Eigen::Vector3d::Zero();
};

// c relative to a from b relative to a and c relative to b: the pose by (2.31), omega by (2.45) and
// ddot by differentiating d_a^c = d_a^b + R_a^b d_b^c as in (2.41).
Relative compose(const Relative& ab, const Relative& bc) {
    const Eigen::Vector3d d = ab.R * bc.d;  // d_b^c in a's coordinates
    return {ab.R * bc.R, ab.d + d, ab.omega + ab.R * bc.omega, ab.d_dot + ab.omega.cross(d) + ab.R * bc.d_dot};
}

// One motion relative to the axes before it: Rot(u, theta) turns at u thetadot (2.40), Trl(u s) moves at u sdot.
Relative elementary(const Motion& motion, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& qdot) {
    const double amount = motion.amount(q), rate = motion.amount.rate(qdot);
    Relative m;
    if (motion.kind == Motion::Kind::rotation) {
        m.R = rotation_about(motion.axis, amount);
        m.omega = motion.axis * rate;
    } else {
        m.d = motion.axis * amount;
        m.d_dot = motion.axis * rate;
    }
    return m;
}

// The frame relative to the world: the parent's, composed with the frame relative to its parent.
Relative absolute(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& qdot, int frame) {
    assert(q.size() == model.dof() && qdot.size() == model.dof());
    assert(frame >= 0 && static_cast<std::size_t>(frame) < model.frames.size());
    if (frame == 0) return {};
    Relative relative;
    for (const Motion& motion : model.frames[frame].motions) relative = compose(relative, elementary(motion, q, qdot));
    return compose(absolute(model, q, qdot, model.frames[frame].parent), relative);
}

}  // namespace

Eigen::Vector3d angular_velocity(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qdot, int frame) {
    return absolute(model, q, qdot, frame).omega;
}

Eigen::Vector3d origin_velocity(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& qdot, int frame) {
    return absolute(model, q, qdot, frame).d_dot;
}

Eigen::Vector3d point_velocity(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& qdot, int point) {
    assert(point >= 0 && static_cast<std::size_t>(point) < model.points.size());
    const Point& p = model.points[point];
    const Relative frame = absolute(model, q, qdot, p.frame);
    return frame.d_dot + frame.omega.cross(frame.R * p.position);
}

}  // namespace kingen::rt
