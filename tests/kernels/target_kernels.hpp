// One Jacobian target's generated kernels, found in the header's tables: for every entry of jacobian_kernels, the
// entries of pose/position, J̇q̇, pose_and_jacobian/position_and_jacobian and (frames) body_jacobian with its target.
#pragma once

#include "kernel_tables.hpp"

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <string_view>
#include <type_traits>
#include <vector>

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

// Every target of jacobian_kernels, frames and points each in that table's order.
template <class Kin, class S>
struct Targets {
    std::vector<FrameKernels<S, Kin::dof, typename Kin::Params>> frames;
    std::vector<PointKernels<S, Kin::dof, typename Kin::Params>> points;
};

// A target is a frame if pose_and_jacobian_kernels has it, a point if position_and_jacobian_kernels has it; it
// must be one of them and have every kernel of its kind.
template <class Kin, class S>
Targets<Kin, S> find_targets() {
    using T = typename Kin::template Tables<S>;
    Targets<Kin, S> out;
    for (const auto& entry : T::jacobian().entries) {
        const std::string_view target = entry.target;
        INFO("Jacobian target " << target);
        const auto dot = function_for(T::jacobian_dot_qdot(), target);
        const auto pose_and_jacobian = function_for(T::pose_and_jacobian(), target);
        const auto position_and_jacobian = function_for(T::position_and_jacobian(), target);
        REQUIRE(dot);
        REQUIRE((pose_and_jacobian == nullptr) != (position_and_jacobian == nullptr));
        if (pose_and_jacobian) {
            const auto pose = function_for(T::pose(), target);
            const auto body_jacobian = function_for(T::body_jacobian(), target);
            REQUIRE(pose);
            REQUIRE(body_jacobian);
            out.frames.push_back({target, pose, entry.function, dot, pose_and_jacobian, body_jacobian});
        } else {
            const auto position = function_for(T::position(), target);
            REQUIRE(position);
            out.points.push_back({target, position, entry.function, dot, position_and_jacobian});
        }
    }
    return out;
}

// Calls visit(target<S>, target<double>) for every Jacobian target (TargetKernels), frames first; `targets` and
// `references` from find_targets, in the same order.
template <class Kin, class S, class Visit>
void for_each_target(const Targets<Kin, S>& targets, const Targets<Kin, double>& references, Visit&& visit) {
    const auto each = [&](const auto& of_kind, const auto& references_of_kind) {
        for (std::size_t i = 0; i < of_kind.size(); ++i) visit(of_kind[i], references_of_kind[i]);
    };
    each(targets.frames, references.frames);
    each(targets.points, references.points);
}

// Calls visit(target) for every Jacobian target of double kernels.
template <class Kin, class Visit>
void for_each_target(const Targets<Kin, double>& targets, Visit&& visit) {
    for_each_target(targets, targets, [&](const auto& t, const auto&) { visit(t); });
}

}  // namespace kingen::kernel_tests
