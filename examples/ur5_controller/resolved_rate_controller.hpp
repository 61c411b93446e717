// Resolved-rate Cartesian control of the UR5's tool frame on generated kernels (ur5.hpp, made by
// kingen_add_kinematics from specs/ur5.yaml), and the reference trajectory it tracks.
#pragma once

#include "ur5.hpp"

#include <kingen/rt/ik.hpp>  // pose_error, joint_limits

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cmath>

namespace example {

using Joints = Eigen::Matrix<double, ur5::dof, 1>;
using Twist = Eigen::Matrix<double, 6, 1>;  // [v; omega], world coordinates
using Jacobian = Eigen::Matrix<double, 6, ur5::dof>;

struct Gains {
    double position = 50.0;     // K for the position error [1/s]
    double orientation = 50.0;  // K for the orientation error [1/s]
    double damping = 0.02;      // lambda in J^T (J J^T + lambda^2 E)^-1
};

// Each step: H and J from one generated kernel call; e = [p_d - p; rotation vector of R_d R^T];
// qdot = J^T (J J^T + lambda^2 E)^-1 (K e + twist_d), a damped least-squares step that stays bounded
// near singularities; q += qdot dt, clamped to the spec's joint limits. Fixed-size Eigen types only:
// no heap, no exceptions.
class ResolvedRateController {
public:
    ResolvedRateController(const Joints& q, double dt, const Gains& gains = {}) noexcept
        : q_(q), dt_(dt), gains_(gains), limits_(kingen::rt::joint_limits(ur5::lower_limits, ur5::upper_limits)) {}

    // One control period towards the desired pose H_d moving with the twist twist_d.
    void step(const Eigen::Matrix4d& H_d, const Twist& twist_d) noexcept {
        ur5::pose_and_jacobian_tool0(q_, H_, J_);
        error_ = kingen::rt::pose_error(H_d, H_);
        Twist command = twist_d;
        command.head<3>() += gains_.position * error_.head<3>();
        command.tail<3>() += gains_.orientation * error_.tail<3>();
        Eigen::Matrix<double, 6, 6> A = J_ * J_.transpose();
        A.diagonal().array() += gains_.damping * gains_.damping;
        qdot_ = J_.transpose() * A.ldlt().solve(command);
        q_ = (q_ + dt_ * qdot_).cwiseMax(limits_.lower).cwiseMin(limits_.upper);
    }

    const Joints& q() const noexcept { return q_; }        // the joint command after the last step
    const Joints& qdot() const noexcept { return qdot_; }  // the joint rates of the last step
    const Twist& error() const noexcept { return error_; }  // e before the last step
    const Eigen::Matrix4d& pose() const noexcept { return H_; }

private:
    Joints q_;
    double dt_;
    Gains gains_;
    kingen::rt::JointLimits<ur5::dof> limits_;
    Eigen::Matrix4d H_ = Eigen::Matrix4d::Identity();
    Jacobian J_ = Jacobian::Zero();
    Twist error_ = Twist::Zero();
    Joints qdot_ = Joints::Zero();
};

// A circle of radius r in the plane spanned by u and v (unit, orthogonal), starting and ending at rest at
// H_start (a quintic time scaling of the angle over the period T), at the start's constant orientation.
class CircleTrajectory {
public:
    CircleTrajectory(const Eigen::Matrix4d& H_start, const Eigen::Vector3d& u, const Eigen::Vector3d& v, double r,
                     double T) noexcept
        : H_start_(H_start), center_(H_start.topRightCorner<3, 1>() - r * u), u_(u), v_(v), r_(r), T_(T) {}

    // The desired pose and twist at time t (held at the end after T).
    void at(double t, Eigen::Matrix4d& H_d, Twist& twist_d) const noexcept {
        constexpr double two_pi = 6.283185307179586476925286766559;
        const double tau = std::min(std::max(t / T_, 0.0), 1.0);
        const double s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);            // 0 -> 1
        const double s_dot = 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau) / T_;              // ds/dt
        const double phi = two_pi * s, phi_dot = two_pi * s_dot;
        H_d = H_start_;
        H_d.topRightCorner<3, 1>() = center_ + r_ * (std::cos(phi) * u_ + std::sin(phi) * v_);
        twist_d.head<3>() = r_ * phi_dot * (-std::sin(phi) * u_ + std::cos(phi) * v_);
        twist_d.tail<3>().setZero();
    }

    double period() const noexcept { return T_; }

private:
    Eigen::Matrix4d H_start_;
    Eigen::Vector3d center_, u_, v_;
    double r_, T_;
};

// The demo's scene: the tool at (-0.45, -0.15, 0.30) m with its z axis pointing down, in front of the
// base (the UR5's DH table reaches out along -x at q = 0), and a "home" configuration near it.
inline Eigen::Matrix4d start_pose() noexcept {
    Eigen::Matrix4d H = Eigen::Matrix4d::Identity();
    H.topLeftCorner<3, 3>() << 1, 0, 0,
                               0, -1, 0,
                               0, 0, -1;
    H.topRightCorner<3, 1>() << -0.45, -0.15, 0.30;
    return H;
}

inline Joints home() noexcept {
    Joints q;
    q << 0.0, -1.57, 1.57, -1.57, -1.57, 0.0;
    return q;
}

}  // namespace example
