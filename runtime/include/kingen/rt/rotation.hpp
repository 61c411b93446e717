// Rotation matrices: the elementary rotations (lecture 2.6-2.8) and the rotation about any unit axis.
#pragma once

#include "kingen/rt/homogeneous.hpp"  // skew

#include <Eigen/Core>

#include <cmath>
#include <type_traits>

namespace kingen::rt {

// Templated on the scalar so autodiff types work too; an integer angle would be truncated silently.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> rotation_x(Scalar angle) {
    static_assert(!std::is_integral_v<Scalar>, "angle must not be an integer");
    using std::cos, std::sin;
    const Scalar c = cos(angle), s = sin(angle);
    Eigen::Matrix<Scalar, 3, 3> R;
    R << Scalar(1), Scalar(0), Scalar(0),
         Scalar(0), c, -s,
         Scalar(0), s, c;
    return R;
}

template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> rotation_y(Scalar angle) {
    static_assert(!std::is_integral_v<Scalar>, "angle must not be an integer");
    using std::cos, std::sin;
    const Scalar c = cos(angle), s = sin(angle);
    Eigen::Matrix<Scalar, 3, 3> R;
    R << c, Scalar(0), s,
         Scalar(0), Scalar(1), Scalar(0),
         -s, Scalar(0), c;
    return R;
}

template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> rotation_z(Scalar angle) {
    static_assert(!std::is_integral_v<Scalar>, "angle must not be an integer");
    using std::cos, std::sin;
    const Scalar c = cos(angle), s = sin(angle);
    Eigen::Matrix<Scalar, 3, 3> R;
    R << c, -s, Scalar(0),
         s, c, Scalar(0),
         Scalar(0), Scalar(0), Scalar(1);
    return R;
}

// Rodrigues in projection form, R = u u^T + c (E - u u^T) + s S(u) for a unit axis u: exact for
// coordinate axes (reproduces rotation_x/y/z exactly, unlike c E + (1 - c) u u^T + s S(u)).
// The axis is not normalized here: callers hold unit axes, and normalizing would hide a wrong one.
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, 3, 3> rotation_about(const Eigen::MatrixBase<Derived>& unit_axis,
                                                             typename Derived::Scalar angle) {
    EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 3);
    using Scalar = typename Derived::Scalar;
    using std::cos, std::sin;
    const Scalar c = cos(angle), s = sin(angle);
    const Eigen::Matrix<Scalar, 3, 3> along = unit_axis * unit_axis.transpose();
    return along + c * (Eigen::Matrix<Scalar, 3, 3>::Identity() - along) + s * skew(unit_axis);
}

}  // namespace kingen::rt
