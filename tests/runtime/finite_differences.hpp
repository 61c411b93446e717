// Central finite differences of the runtime's own forward kinematics: the independent reference
// that the tests of Jacobians, velocities and twists compare against.
#pragma once

#include "kingen/rt/forward_kinematics.hpp"
#include "kingen/rt/homogeneous.hpp"
#include "kingen/rt/jacobian.hpp"
#include "kingen/rt/model.hpp"

#include "test_models.hpp"
#include "test_support.hpp"

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace kingen::rt::test {

// Truncation h^2 |f'''| / 6 and rounding ~1e-16 |f| / h balance near h = 1e-5 for |f| up to ~10.
constexpr double step = 1e-5;

// A frame or a point of a model: the tests treat the Jacobians of both alike.
struct Target {
    bool point = false;
    int index = 0;
};

// The pose of a frame; for a point, its frame's rotation at the point's position.
inline Eigen::Matrix4d placement(const Model& model, const Eigen::VectorXd& q, Target target) {
    if (!target.point) return pose(model, q, target.index);
    const Eigen::Matrix4d H = pose(model, q, model.points[target.index].frame);
    return homogeneous(H.topLeftCorner<3, 3>(), position(model, q, target.index));
}

// dH/dt along q + t qdot at t = 0.
inline Eigen::Matrix4d placement_rate(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                                      Target target) {
    return (placement(model, q + step * qdot, target) - placement(model, q - step * qdot, target)) / (2 * step);
}

// [pdot; vee(Rdot R^T)] (2.36): the twist in world coordinates.
inline Vector6d world_twist(const Eigen::Matrix4d& H, const Eigen::Matrix4d& H_dot) {
    return (Vector6d() << H_dot.topRightCorner<3, 1>(),
            vee(H_dot.topLeftCorner<3, 3>() * H.topLeftCorner<3, 3>().transpose()))
        .finished();
}

// [R^T pdot; vee(R^T Rdot)]: the twist in the frame's own coordinates.
inline Vector6d body_twist(const Eigen::Matrix4d& H, const Eigen::Matrix4d& H_dot) {
    const Eigen::Matrix3d Rt = H.topLeftCorner<3, 3>().transpose();
    return (Vector6d() << Rt * H_dot.topRightCorner<3, 1>(), vee(Rt * H_dot.topLeftCorner<3, 3>())).finished();
}

// Column j: the twist when q_j alone moves at unit rate.
template <typename Twist>
Jacobian difference_jacobian(const Model& model, const Eigen::VectorXd& q, Target target, Twist twist) {
    const Eigen::Matrix4d H = placement(model, q, target);
    Jacobian J(6, model.dof());
    for (int j = 0; j < model.dof(); ++j)
        J.col(j) = twist(H, placement_rate(model, q, Eigen::VectorXd::Unit(model.dof(), j), target));
    return J;
}

// The runtime's Jacobian of a target, world or body coordinates.
inline Jacobian jacobian_of(const Model& model, const Eigen::VectorXd& q, Target target, bool body = false) {
    if (target.point)
        return body ? point_body_jacobian(model, q, target.index) : point_jacobian(model, q, target.index);
    return body ? body_jacobian(model, q, target.index) : jacobian(model, q, target.index);
}

// The test models, each with a name for failure messages.
inline std::vector<std::pair<std::string, Model>> test_models() {
    return {{"two-link arm", TwoLinkArm{}.model()},
            {"tower crane", TowerCrane{}.model()},
            {"coupled arm", CoupledArm{}.model()},
            {"skew chain", SkewChain{}.model()}};
}

// Every frame and every point of a model.
inline std::vector<Target> targets(const Model& model) {
    std::vector<Target> all;
    for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) all.push_back({false, f});
    for (int p = 0; p < static_cast<int>(model.points.size()); ++p) all.push_back({true, p});
    return all;
}

inline std::string describe(const Model& model, Target target) {
    return target.point ? "point " + model.points[target.index].name : "frame " + model.frames[target.index].name;
}

// Joint values and rates: angles and distances within +-pi, rates within +-2.
inline Eigen::VectorXd random_q(Random& random, int dof) {
    Eigen::VectorXd q(dof);
    for (int i = 0; i < dof; ++i) q[i] = random.angle();
    return q;
}
inline Eigen::VectorXd random_qdot(Random& random, int dof) {
    Eigen::VectorXd qdot(dof);
    for (int i = 0; i < dof; ++i) qdot[i] = random.uniform(-2, 2);
    return qdot;
}

}  // namespace kingen::rt::test
