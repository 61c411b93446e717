// Homogeneous transformations H = [R d; 0 1] (lecture 2.25-2.31) and the skew-symmetric map S(u) (2.37).
#pragma once

#include <Eigen/Core>

namespace kingen::rt {

// H = [R d; 0^T 1] (2.25): maps frame-local coordinates p_1 to p_0 = d + R p_1 (2.22).
template <typename DerivedR, typename DerivedD>
Eigen::Matrix<typename DerivedR::Scalar, 4, 4> homogeneous(const Eigen::MatrixBase<DerivedR>& R,
                                                           const Eigen::MatrixBase<DerivedD>& d) {
    EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(DerivedR, 3, 3);
    EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedD, 3);
    using Scalar = typename DerivedR::Scalar;
    Eigen::Matrix<Scalar, 4, 4> H;
    H.template topLeftCorner<3, 3>() = R;
    H.template topRightCorner<3, 1>() = d;
    H.template bottomRows<1>() << Scalar(0), Scalar(0), Scalar(0), Scalar(1);
    return H;
}

// Pure translation by d (Trl in the formula collection).
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, 4, 4> homogeneous_translation(const Eigen::MatrixBase<Derived>& d) {
    return homogeneous(Eigen::Matrix<typename Derived::Scalar, 3, 3>::Identity(), d);
}

// H^-1 = [R^T -R^T d; 0^T 1] (2.30): exact for rigid motions, unlike a general 4x4 inverse.
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, 4, 4> homogeneous_inverse(const Eigen::MatrixBase<Derived>& H) {
    EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(Derived, 4, 4);
    const auto Rt = H.template topLeftCorner<3, 3>().transpose();
    return homogeneous(Rt, -(Rt * H.template topRightCorner<3, 1>()));
}

// S(u) (2.37): S(u) v = u x v (2.43).
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, 3, 3> skew(const Eigen::MatrixBase<Derived>& u) {
    EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 3);
    using Scalar = typename Derived::Scalar;
    Eigen::Matrix<Scalar, 3, 3> S;
    S << Scalar(0), -u(2), u(1),
         u(2), Scalar(0), -u(0),
         -u(1), u(0), Scalar(0);
    return S;
}

// The inverse of skew: reads u from the entries below the diagonal of a skew-symmetric S.
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, 3, 1> vee(const Eigen::MatrixBase<Derived>& S) {
    EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(Derived, 3, 3);
    return {S(2, 1), S(0, 2), S(1, 0)};
}

}  // namespace kingen::rt
