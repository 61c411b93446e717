// Unit quaternions, axis-angle and dual quaternions (slides' appendix): conversions to and from R and H.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace kingen::rt {

// Quaternions are Eigen::Quaterniond, the Hamilton product q1 * q2; a quaternion q = w + x i + y j + z k
// rotates a vector v (as the pure quaternion 0 + v) to q v q*. Mind Eigen's argument orders: the
// constructor takes (w, x, y, z), coeffs() stores (x, y, z, w).

// R -> q by Shepperd's method: of w^2, x^2, y^2, z^2, all linear in the diagonal of R
// (4w^2 = 1 + tr R, 4x^2 = 1 + 2 R(0,0) - tr R, ...), the largest is taken by a square root and the other
// three from sums or differences of off-diagonal pairs divided by it, so no small number is divided by.
// Sign convention: w >= 0 (q and -q are the same rotation); at w = 0 (rotations by pi) the component
// taken by the square root is positive. The result is normalized, so a rounding-perturbed R still gives
// a unit quaternion. R must be a rotation matrix; nothing is checked.
Eigen::Quaterniond quaternion_from_rotation(const Eigen::Matrix3d& R);

// q -> R = E + s (w S(v) + S(v)^2) with v = (x, y, z) and s = 2 / |q|^2: for a unit q the familiar
// formula; for any non-zero q the rotation of q / |q|.
Eigen::Matrix3d rotation_from_quaternion(const Eigen::Quaterniond& q);

// A rotation by `angle` about the unit `axis` (right-handed).
struct AxisAngle {
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    double angle = 0;  // in [0, pi] as returned by axis_angle_from_rotation
    // The rotation is the identity to within the tolerance, where every axis serves: the x axis and
    // angle 0 were returned (the generator's convention).
    bool axis_undetermined = false;
};

// From q with w >= 0: angle = 2 atan2(|v|, w) in [0, pi], axis = v / |v|. Undetermined where
// |v| = sin(angle / 2) < tolerance (default Eigen::NumTraits<double>::dummy_precision(), 1e-12, the
// generated kernels' threshold). At angle pi both axis and -axis are right; Shepperd's sign decides.
AxisAngle axis_angle_from_rotation(const Eigen::Matrix3d& R, double tolerance = Eigen::NumTraits<double>::dummy_precision());
AxisAngle axis_angle_from_quaternion(const Eigen::Quaterniond& q,
                                     double tolerance = Eigen::NumTraits<double>::dummy_precision());

// Rodrigues (rotation_about in rotation.hpp); the axis must be a unit vector.
Eigen::Matrix3d rotation_from_axis_angle(const AxisAngle& axis_angle);
Eigen::Quaterniond quaternion_from_axis_angle(const AxisAngle& axis_angle);  // (cos(angle/2), sin(angle/2) axis)

// The pose H = [R t; 0 1] as the unit dual quaternion q_r + eps q_d (eps^2 = 0) with q_r the rotation's
// quaternion and q_d = 1/2 t q_r (t as the pure quaternion 0 + t). Then the product of dual quaternions
// (q_r1 + eps q_d1)(q_r2 + eps q_d2) = q_r1 q_r2 + eps (q_r1 q_d2 + q_d1 q_r2) is the pose H1 H2.
struct DualQuaternion {
    Eigen::Quaterniond real = Eigen::Quaterniond::Identity();              // q_r, unit
    Eigen::Quaterniond dual = Eigen::Quaterniond(0.0, 0.0, 0.0, 0.0);  // q_d, with q_r . q_d = 0
};

DualQuaternion operator*(const DualQuaternion& first, const DualQuaternion& second);

// q_r by quaternion_from_rotation (w >= 0), so H -> dual quaternion -> H is the identity.
DualQuaternion dual_quaternion_from_homogeneous(const Eigen::Matrix4d& H);
// R from q_r, t = 2 q_d q_r*. q_r must be a unit quaternion, as every function here returns it.
Eigen::Matrix4d homogeneous_from_dual_quaternion(const DualQuaternion& pose);

// The inverse pose H^-1 (2.30): q_r* + eps q_d*.
DualQuaternion dual_quaternion_inverse(const DualQuaternion& pose);

// The point p moved by the pose, R p + t, computed as the dual quaternion sandwich
// (q_r + eps q_d)(1 + eps p)(q_r* - eps q_d*) = 1 + eps (R p + t).
Eigen::Vector3d transform_point(const DualQuaternion& pose, const Eigen::Vector3d& p);

}  // namespace kingen::rt
