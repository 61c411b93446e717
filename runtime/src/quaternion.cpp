// Quaternion, axis-angle and dual-quaternion conversions; Shepperd's branch choice matches the
// generator's symbolic quaternion (generator/kingen/derive/orientation.cpp).
#include "kingen/rt/quaternion.hpp"

#include "kingen/rt/homogeneous.hpp"
#include "kingen/rt/rotation.hpp"

#include <cmath>

namespace kingen::rt {

namespace {

Eigen::Quaterniond pure(const Eigen::Vector3d& v) { return Eigen::Quaterniond(0.0, v.x(), v.y(), v.z()); }

// Eigen's Quaternion has a product but no sum.
Eigen::Quaterniond sum(const Eigen::Quaterniond& q1, const Eigen::Quaterniond& q2) {
    return Eigen::Quaterniond(Eigen::Vector4d(q1.coeffs() + q2.coeffs()));
}

Eigen::Quaterniond difference(const Eigen::Quaterniond& q1, const Eigen::Quaterniond& q2) {
    return Eigen::Quaterniond(Eigen::Vector4d(q1.coeffs() - q2.coeffs()));
}

}  // namespace

Eigen::Quaterniond quaternion_from_rotation(const Eigen::Matrix3d& R) {
    const double trace = R(0, 0) + R(1, 1) + R(2, 2);
    // 4w^2 - 4x^2 = 2 (tr R - R(0,0)) etc., so w^2 is the largest iff tr R is at least every diagonal
    // entry, and x^2 >= y^2 iff R(0,0) >= R(1,1): the four squares are compared without computing them.
    const double largest_yz = R(1, 1) > R(2, 2) ? R(1, 1) : R(2, 2);
    const double largest = R(0, 0) > largest_yz ? R(0, 0) : largest_yz;
    // The four squares sum to 1, so the largest is at least 1/4: every divisor below is at least 2.
    double w, x, y, z;
    if (trace >= largest) {
        w = std::sqrt(1 + trace) / 2;
        x = (R(2, 1) - R(1, 2)) / (4 * w);
        y = (R(0, 2) - R(2, 0)) / (4 * w);
        z = (R(1, 0) - R(0, 1)) / (4 * w);
    } else if (R(0, 0) >= largest_yz) {
        x = std::sqrt(1 + R(0, 0) - R(1, 1) - R(2, 2)) / 2;
        w = (R(2, 1) - R(1, 2)) / (4 * x);
        y = (R(0, 1) + R(1, 0)) / (4 * x);
        z = (R(0, 2) + R(2, 0)) / (4 * x);
    } else if (R(1, 1) >= R(2, 2)) {
        y = std::sqrt(1 - R(0, 0) + R(1, 1) - R(2, 2)) / 2;
        w = (R(0, 2) - R(2, 0)) / (4 * y);
        x = (R(0, 1) + R(1, 0)) / (4 * y);
        z = (R(1, 2) + R(2, 1)) / (4 * y);
    } else {
        z = std::sqrt(1 - R(0, 0) - R(1, 1) + R(2, 2)) / 2;
        w = (R(1, 0) - R(0, 1)) / (4 * z);
        x = (R(0, 2) + R(2, 0)) / (4 * z);
        y = (R(1, 2) + R(2, 1)) / (4 * z);
    }
    // Only the w branch has w >= 0 by construction; the others take their own component positive.
    Eigen::Quaterniond q = w < 0 ? Eigen::Quaterniond(-w, -x, -y, -z) : Eigen::Quaterniond(w, x, y, z);
    q.normalize();
    return q;
}

Eigen::Matrix3d rotation_from_quaternion(const Eigen::Quaterniond& q) {
    const Eigen::Matrix3d S = skew(q.vec());
    return Eigen::Matrix3d::Identity() + (2 / q.squaredNorm()) * (q.w() * S + S * S);
}

AxisAngle axis_angle_from_quaternion(const Eigen::Quaterniond& q, double tolerance) {
    const Eigen::Quaterniond unit = q.w() < 0 ? Eigen::Quaterniond(-q.coeffs()).normalized() : q.normalized();
    const double sine = unit.vec().norm();  // sin(angle / 2)
    AxisAngle out;
    if (sine < tolerance) {
        // The identity to within the tolerance: the convention of the generated kernels.
        out.axis_undetermined = true;
        return out;
    }
    out.axis = unit.vec() / sine;
    // atan2 rather than 2 acos(w): accurate for angles near 0 and near pi alike.
    out.angle = 2 * std::atan2(sine, unit.w());
    return out;
}

AxisAngle axis_angle_from_rotation(const Eigen::Matrix3d& R, double tolerance) {
    return axis_angle_from_quaternion(quaternion_from_rotation(R), tolerance);
}

Eigen::Matrix3d rotation_from_axis_angle(const AxisAngle& axis_angle) {
    return rotation_about(axis_angle.axis, axis_angle.angle);
}

Eigen::Quaterniond quaternion_from_axis_angle(const AxisAngle& axis_angle) {
    const double half = axis_angle.angle / 2;
    const Eigen::Vector3d v = std::sin(half) * axis_angle.axis;
    return Eigen::Quaterniond(std::cos(half), v.x(), v.y(), v.z());
}

DualQuaternion operator*(const DualQuaternion& first, const DualQuaternion& second) {
    // (r1 + eps d1)(r2 + eps d2) with eps^2 = 0.
    return {first.real * second.real, sum(first.real * second.dual, first.dual * second.real)};
}

DualQuaternion dual_quaternion_from_homogeneous(const Eigen::Matrix4d& H) {
    DualQuaternion pose;
    pose.real = quaternion_from_rotation(H.topLeftCorner<3, 3>());
    pose.dual = pure(H.topRightCorner<3, 1>()) * pose.real;
    pose.dual.coeffs() *= 0.5;
    return pose;
}

Eigen::Matrix4d homogeneous_from_dual_quaternion(const DualQuaternion& pose) {
    const Eigen::Quaterniond t = pose.dual * pose.real.conjugate();
    return homogeneous(rotation_from_quaternion(pose.real), Eigen::Vector3d(2 * t.vec()));
}

DualQuaternion dual_quaternion_inverse(const DualQuaternion& pose) {
    // (r + eps d)(r* + eps d*) = 1 + eps (r d* + d r*) = 1, since d r* = t / 2 is pure and r d* = (d r*)*.
    return {pose.real.conjugate(), pose.dual.conjugate()};
}

Eigen::Vector3d transform_point(const DualQuaternion& pose, const Eigen::Vector3d& p) {
    // (r + eps d)(1 + eps p) = r + eps (r p + d); times (r* - eps d*) leaves the dual part
    // r p r* + d r* - r d* = R p + t/2 + t/2.
    const Eigen::Quaterniond dual = sum(pose.real * pure(p), pose.dual);
    const Eigen::Quaterniond moved = difference(dual * pose.real.conjugate(), pose.real * pose.dual.conjugate());
    return moved.vec();
}

}  // namespace kingen::rt
