// Jdot qdot as the bias accelerations of a forward recursion along the motions, in world coordinates.
#include "kingen/rt/jacobian_derivative.hpp"

#include "kingen/rt/rotation.hpp"

#include <Eigen/Geometry>  // cross

#include <cassert>

namespace kingen::rt {

namespace {

// The recursion's state after some motions: rotation so far, angular velocity omega, and the parts
// of angular and linear acceleration that remain at qddot = 0 (alpha, a). Neither the position nor
// the linear velocity is needed: the bias terms involve only offsets between origins and omega.
struct Bias {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d omega = Eigen::Vector3d::Zero(), alpha = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero();

    // Turning at rate theta_dot about the world axis z, which itself turns with omega:
    // d/dt (z theta_dot) = (omega x z) theta_dot + z theta_ddot.
    void rotate(const Eigen::Vector3d& z, double theta_dot) {
        alpha += omega.cross(z) * theta_dot;
        omega += z * theta_dot;
    }
    // Moving the origin by r whose rate relative to the turning axes is r_rate (rdot = omega x r + r_rate):
    // rddot = alpha x r + omega x (omega x r) + 2 omega x r_rate at qddot = 0.
    void translate(const Eigen::Vector3d& r, const Eigen::Vector3d& r_rate) {
        a += alpha.cross(r) + omega.cross(omega.cross(r)) + 2.0 * omega.cross(r_rate);
    }
    Vector6d stacked() const { return (Vector6d() << a, alpha).finished(); }
};

// The state at the frame: its parent's state, then the frame's motions in order.
Bias bias(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qdot,
          int frame) {
    if (frame == 0) return {};
    Bias b = bias(model, q, qdot, model.frames[frame].parent);
    for (const Motion& motion : model.frames[frame].motions) {
        const Eigen::Vector3d axis = b.R * motion.axis;
        const double amount = motion.amount(q), rate = motion.amount.rate(qdot);
        if (motion.kind == Motion::Kind::rotation) {
            b.rotate(axis, rate);
            b.R = b.R * rotation_about(motion.axis, amount);
        } else {
            b.translate(axis * amount, axis * rate);
        }
    }
    return b;
}

}  // namespace

Vector6d frame_jacobian_dot_qdot(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qdot, int frame) {
    assert(q.size() == model.dof() && qdot.size() == model.dof());
    assert(frame >= 0 && static_cast<std::size_t>(frame) < model.frames.size());
    return bias(model, q, qdot, frame).stacked();
}

Vector6d point_jacobian_dot_qdot(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qdot, int point) {
    assert(q.size() == model.dof() && qdot.size() == model.dof());
    assert(point >= 0 && static_cast<std::size_t>(point) < model.points.size());
    const Point& p = model.points[point];
    Bias b = bias(model, q, qdot, p.frame);
    b.translate(b.R * p.position, Eigen::Vector3d::Zero());  // fixed in the frame
    return b.stacked();
}

}  // namespace kingen::rt
