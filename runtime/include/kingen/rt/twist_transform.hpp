// 6x6 transforms of twists [v; omega] between a frame and a tool frame rigidly attached to it.
#pragma once

#include "kingen/rt/homogeneous.hpp"  // skew

#include <Eigen/Core>

namespace kingen::rt {

// A frame's twist in its own coordinates: v the velocity of its origin, omega its angular velocity,
// as the body Jacobian gives them. With H_n^tool = [R o; 0 1] the tool turns with the frame,
// omega^n = R omega^tool, and its origin o moves at v_n^n + omega^n x o, hence (formula collection,
// "Berechnung der Werkzeug-Geschwindigkeit", whose print garbles S(o) as S(o_n^0)):
//   [v_n^n; omega^n] = [R, S(o) R; 0, R] [v_tool^tool; omega^tool].
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, 6, 6> twist_transform(const Eigen::MatrixBase<Derived>& H_n_tool) {
    EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(Derived, 4, 4);
    using Scalar = typename Derived::Scalar;
    const Eigen::Matrix<Scalar, 3, 3> R = H_n_tool.template topLeftCorner<3, 3>();
    Eigen::Matrix<Scalar, 6, 6> X;
    X << R, skew(H_n_tool.template topRightCorner<3, 1>()) * R,  //
        Eigen::Matrix<Scalar, 3, 3>::Zero(), R;
    return X;
}

// The inverse map, [v_tool^tool; omega^tool] = [R^T, -R^T S(o); 0, R^T] [v_n^n; omega^n]
// (= twist_transform of H_n^tool's inverse).
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, 6, 6> inverse_twist_transform(const Eigen::MatrixBase<Derived>& H_n_tool) {
    EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(Derived, 4, 4);
    using Scalar = typename Derived::Scalar;
    const Eigen::Matrix<Scalar, 3, 3> Rt = H_n_tool.template topLeftCorner<3, 3>().transpose();
    Eigen::Matrix<Scalar, 6, 6> X;
    X << Rt, -(Rt * skew(H_n_tool.template topRightCorner<3, 1>())),  //
        Eigen::Matrix<Scalar, 3, 3>::Zero(), Rt;
    return X;
}

}  // namespace kingen::rt
