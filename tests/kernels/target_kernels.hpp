// One Jacobian target's generated kernels, as listed per spec by the header that write_targets.cpp writes.
#pragma once

#include <Eigen/Core>

#include <string_view>
#include <type_traits>

namespace kingen::kernel_tests {

// Placement is what locates the target: the pose H (frames) or the world position x (points).
template <class S, int dof, class Params, class PlacementType>
struct TargetKernels {
    using Placement = PlacementType;
    using Q = Eigen::Matrix<S, dof, 1>;
    using Jacobian = Eigen::Matrix<S, 6, dof>;

    std::string_view name;
    Placement (*placement)(const Q&, const Params&) noexcept;  // pose_<F> or position_<P>
    Jacobian (*jacobian)(const Q&, const Params&) noexcept;
    Eigen::Matrix<S, 6, 1> (*jacobian_dot_qdot)(const Q&, const Q&, const Params&) noexcept;
    void (*placement_and_jacobian)(const Q&, Placement&, Jacobian&, const Params&) noexcept;
    Jacobian (*body_jacobian)(const Q&, const Params&) noexcept = nullptr;  // frames only

    static constexpr bool is_frame = Placement::RowsAtCompileTime == 4;
};

template <class S, int dof, class Params>
using FrameKernels = TargetKernels<S, dof, Params, Eigen::Matrix<S, 4, 4>>;
template <class S, int dof, class Params>
using PointKernels = TargetKernels<S, dof, Params, Eigen::Matrix<S, 3, 1>>;

// For generic visitors: is_frame_target<decltype(t)> of a TargetKernels reference t.
template <class T>
inline constexpr bool is_frame_target = std::decay_t<T>::is_frame;

}  // namespace kingen::kernel_tests
