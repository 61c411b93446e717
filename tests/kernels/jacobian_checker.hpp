// Checks of one spec's Jacobian kernels (jacobian, body_jacobian, J̇q̇, the combined kernels), instantiated per spec
// by kernel_test.cpp.in; Kin as in kernel_checker.hpp, each target's kernels from find_targets. Float and AutoDiff
// values of these kernels are covered there too, via for_each_kernel. A chain without joints has no Jacobian
// kernels: there each check asserts that instead (check_no_jacobian_kernels).
#pragma once

#include "kernel_checker.hpp"

#include "kingen/ir/kernel_kind.hpp"

#include <kingen/rt/jacobian.hpp>
#include <kingen/rt/jacobian_derivative.hpp>

#include <algorithm>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace kingen::kernel_tests {

// The Jacobian that derivatives of a placement imply, column j from dX/dq_j = derivative(j). For a pose
// [dp; vee(dR Rᵀ)]: dR Rᵀ is skew (R Rᵀ = I), so ω is read off its antisymmetric part. For a position only the
// v rows, the ones a point's position determines.
template <int dof, class Derivative>
Eigen::Matrix<double, 6, dof> implied_jacobian(const Eigen::Matrix4d& H, const Derivative& derivative) {
    Eigen::Matrix<double, 6, dof> J;
    for (int j = 0; j < dof; ++j) {
        const Eigen::Matrix4d dH = derivative(j);
        const Eigen::Matrix3d W = dH.topLeftCorner<3, 3>() * H.topLeftCorner<3, 3>().transpose();
        J.col(j) << dH.topRightCorner<3, 1>(), (W(2, 1) - W(1, 2)) / 2, (W(0, 2) - W(2, 0)) / 2,
            (W(1, 0) - W(0, 1)) / 2;
    }
    return J;
}
template <int dof, class Derivative>
Eigen::Matrix<double, 3, dof> implied_jacobian(const Eigen::Vector3d&, const Derivative& derivative) {
    Eigen::Matrix<double, 3, dof> J;
    for (int j = 0; j < dof; ++j) J.col(j) = derivative(j);
    return J;
}

// Name of one of a target's kernels, e.g. name_of(ir::KernelKind::jacobian, t) == "jacobian_tip".
template <class Target>
std::string name_of(ir::KernelKind kind, const Target& t) {
    return ir::kernel_name(kind, std::string(t.name));
}

// The runtime's counterparts of one target's kernels.
struct RuntimeTarget {
    const rt::Model* model;
    bool frame;
    int index;

    rt::Jacobian jacobian(const Eigen::VectorXd& q) const {
        return frame ? rt::jacobian(*model, q, index) : rt::point_jacobian(*model, q, index);
    }
    rt::Jacobian body_jacobian(const Eigen::VectorXd& q) const {
        return frame ? rt::body_jacobian(*model, q, index) : rt::point_body_jacobian(*model, q, index);
    }
    rt::Vector6d jacobian_dot_qdot(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) const {
        return frame ? rt::frame_jacobian_dot_qdot(*model, q, qdot, index)
                     : rt::point_jacobian_dot_qdot(*model, q, qdot, index);
    }
};

// What every Jacobian check asserts for a chain without joints (Kin::dof == 0): its header has no Jacobian kernels,
// neither in the Jacobian kinds' tables nor in the descriptor.
template <class Kin>
void check_no_jacobian_kernels(const std::string& spec) {
    load_model<Kin>(spec);
    using T = typename Kin::template Tables<double>;
    const auto none = [](const auto& table) {
        INFO("table " << table.name << "_kernels");
        CHECK(table.entries.empty());
        CHECK_FALSE(has_kind(Kin::kernels, table.kind));
    };
    none(T::jacobian());
    none(T::body_jacobian());
    none(T::jacobian_dot_qdot());
    none(T::pose_and_jacobian());
    none(T::position_and_jacobian());
}

// The names of the targets of a table's entries, in its order.
template <class Table>
std::vector<std::string> targets_of(const Table& table) {
    std::vector<std::string> out;
    for (const auto& entry : table.entries) out.emplace_back(entry.target);
    return out;
}

// The Jacobian tables list exactly the model's Jacobian targets in its order: jacobian and J̇q̇ every target,
// body_jacobian and pose_and_jacobian the frames, position_and_jacobian the points; so find_targets, which the
// other checks go through, finds every target with all of its kernels.
template <class Kin>
void check_jacobian_tables(const std::string& spec) {
    if constexpr (Kin::dof == 0) {
        check_no_jacobian_kernels<Kin>(spec);
    } else {
        const model::Model m = load_model<Kin>(spec);
        using T = typename Kin::template Tables<double>;
        std::vector<std::string> all, frames, points;
        for (const model::Target& t : m.jacobians) {
            all.push_back(m.name_of(t));
            (t.kind == model::Target::Kind::frame ? frames : points).push_back(m.name_of(t));
        }
        CHECK(targets_of(T::jacobian()) == all);
        CHECK(targets_of(T::jacobian_dot_qdot()) == all);
        CHECK(targets_of(T::body_jacobian()) == frames);
        CHECK(targets_of(T::pose_and_jacobian()) == frames);
        CHECK(targets_of(T::position_and_jacobian()) == points);
        const Targets<Kin, double> targets = find_targets<Kin, double>();
        CHECK(targets.frames.size() == frames.size());
        CHECK(targets.points.size() == points.size());
    }
}

// jacobian, body_jacobian and J̇q̇ equal the runtime's (written independently of the generator) on the same model.
template <class Kin>
void check_jacobians_against_runtime(const std::string& spec) {
    if constexpr (Kin::dof == 0) {
        check_no_jacobian_kernels<Kin>(spec);
    } else {
        const model::Model m = load_model<Kin>(spec);
        const rt::Model runtime = model::to_runtime(m, model::parameter_values(m));
        const Targets<Kin, double> targets = find_targets<Kin, double>();
        std::vector<RuntimeTarget> counterparts;
        for_each_target(targets, [&](const auto& t) {
            constexpr bool frame = is_frame_target<decltype(t)>;
            const int index = frame ? runtime.frame_index(t.name) : runtime.point_index(t.name);
            INFO("target " << t.name);
            REQUIRE(index >= 0);
            counterparts.push_back({&runtime, frame, index});
        });
        ConfigurationSampler sample(m);
        RateSampler rates(Kin::dof);
        Worst world, body, dot;
        for (int n = 0; n < configurations; ++n) {
            const Eigen::VectorXd q = sample(), qdot = rates();
            const Eigen::Matrix<double, Kin::dof, 1> qk = q, qdk = qdot;
            const RuntimeTarget* r = counterparts.data();
            for_each_target(targets, [&](const auto& t) {
                world.update(deviation(t.jacobian(qk, {}), r->jacobian(q)), name_of(ir::KernelKind::jacobian, t), q);
                if constexpr (is_frame_target<decltype(t)>)
                    body.update(deviation(t.body_jacobian(qk, {}), r->body_jacobian(q)),
                                name_of(ir::KernelKind::body_jacobian, t), q);
                dot.update(deviation(t.jacobian_dot_qdot(qk, qdk, {}), r->jacobian_dot_qdot(q, qdot)),
                           name_of(ir::KernelKind::jacobian_dot_qdot, t), q);
                ++r;
            });
        }
        report("jacobian kernels vs runtime", world, 1e-12);
        report("body_jacobian kernels vs runtime", body, 1e-12);
        report("jacobian_dot_qdot kernels vs runtime", dot, 1e-12);
    }
}

// Against the generated pose and position kernels alone: jacobian vs their central differences, body_jacobian vs
// diag(Rᵀ, Rᵀ) jacobian, and J̇q̇ vs the central difference of jacobian along q̇, times q̇.
// Step h = 1e-5, near the optimum (3 eps)^(1/3) for central differences: truncation h²/6 |X'''| ~ 2e-11 |X| and
// rounding ~ eps |X| / h ~ 2e-11 |X| (lengths set both |X| and |X'''|), so relative to max(1, |X|) the error is
// ~1e-10 (seen: up to 4e-10 for J̇q̇, whose rates add a factor |q̇|² <= dof). The tolerance 1e-7 leaves over two
// orders of margin; a wrong sign, axis or lever arm is O(1). (h = 1e-6 would raise the rounding part tenfold.)
template <class Kin>
void check_jacobians_against_pose_kernels(const std::string& spec) {
    if constexpr (Kin::dof == 0) {
        check_no_jacobian_kernels<Kin>(spec);
    } else {
        constexpr int dof = Kin::dof;
        using Q = Eigen::Matrix<double, dof, 1>;
        constexpr double h = 1e-5;
        const model::Model m = load_model<Kin>(spec);
        const Targets<Kin, double> targets = find_targets<Kin, double>();
        ConfigurationSampler sample(m);
        RateSampler rates(dof);
        Worst jacobian, body, dot;
        for (int n = 0; n < configurations; ++n) {
            const Eigen::VectorXd q = sample();
            const Q qk = q, qdot = rates();
            for_each_target(targets, [&](const auto& t) {
                const auto X = t.placement(qk, {});
                const auto J = t.jacobian(qk, {});
                const auto central = [&](int j) {
                    const Q step = h * Q::Unit(j);
                    return ((t.placement(qk + step, {}) - t.placement(qk - step, {})) / (2 * h)).eval();
                };
                const auto implied = implied_jacobian<dof>(X, central);
                const double scale = std::max(1.0, X.cwiseAbs().maxCoeff());
                jacobian.update(deviation(implied, J.topRows(implied.rows())) / scale,
                                name_of(ir::KernelKind::jacobian, t), q);
                if constexpr (is_frame_target<decltype(t)>) {
                    const Eigen::Matrix3d Rt = X.template topLeftCorner<3, 3>().transpose();
                    Eigen::Matrix<double, 6, dof> rotated;
                    rotated << Rt * J.template topRows<3>(), Rt * J.template bottomRows<3>();
                    body.update(deviation(t.body_jacobian(qk, {}), rotated), name_of(ir::KernelKind::body_jacobian, t),
                                q);
                }
                const auto J_dot = ((t.jacobian(qk + h * qdot, {}) - t.jacobian(qk - h * qdot, {})) / (2 * h)).eval();
                const double J_scale = std::max(1.0, J.cwiseAbs().maxCoeff());
                dot.update(deviation(t.jacobian_dot_qdot(qk, qdot, {}), J_dot * qdot) / J_scale,
                           name_of(ir::KernelKind::jacobian_dot_qdot, t), q);
            });
        }
        report("jacobian vs central differences of the pose/position kernels, relative", jacobian, 1e-7);
        report("body_jacobian vs diag(R^T, R^T) jacobian", body, 1e-12);
        report("jacobian_dot_qdot vs central differences of jacobian along qdot, relative", dot, 1e-7);
    }
}

// pose_and_jacobian_<F> / position_and_jacobian_<P> equal the separate kernels. Not bit for bit: the combined kernel
// sums positions from the tip (suffix sums), so entries may differ by a few ulps; allowed: 4 eps relative to
// max(1, |X|).
template <class Kin>
void check_combined_kernels(const std::string& spec) {
    if constexpr (Kin::dof == 0) {
        check_no_jacobian_kernels<Kin>(spec);
    } else {
        constexpr double eps = std::numeric_limits<double>::epsilon();
        ConfigurationSampler sample(load_model<Kin>(spec));
        const Targets<Kin, double> targets = find_targets<Kin, double>();
        Worst worst;
        for (int n = 0; n < configurations; ++n) {
            const Eigen::VectorXd q = sample();
            const Eigen::Matrix<double, Kin::dof, 1> qk = q;
            for_each_target(targets, [&](const auto& t) {
                using Kernels = std::decay_t<decltype(t)>;
                typename Kernels::Placement X;
                typename Kernels::Jacobian J;
                t.placement_and_jacobian(qk, X, J, {});
                const auto separate = t.placement(qk, {});
                const double scale = eps * std::max(1.0, separate.cwiseAbs().maxCoeff());
                const ir::KernelKind kind =
                    Kernels::is_frame ? ir::KernelKind::pose_and_jacobian : ir::KernelKind::position_and_jacobian;
                worst.update(std::max(deviation(X, separate), deviation(J, t.jacobian(qk, {}))) / scale,
                             name_of(kind, t), q);
            });
        }
        report("combined kernels vs separate kernels, in eps relative to max(1, |X|)", worst, 4);
    }
}

// With S = AutoDiffScalar (derivatives exact, no step): the derivative of the generated pose/position w.r.t. q
// implies the generated Jacobian's columns, and sum_j dJ/dq_j qdot_j qdot equals the generated J̇q̇. Both are pure
// rounding, hence 1e-12 relative to max(1, |X|) and max(1, |J|).
template <class Kin>
void check_autodiff_jacobians(const std::string& spec) {
    if constexpr (Kin::dof == 0) {
        check_no_jacobian_kernels<Kin>(spec);
    } else {
        constexpr int dof = Kin::dof;
        using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, dof, 1>>;
        ConfigurationSampler sample(load_model<Kin>(spec));
        const Targets<Kin, AD> targets = find_targets<Kin, AD>();
        const Targets<Kin, double> references = find_targets<Kin, double>();
        RateSampler rates(dof);
        Worst columns, dot;
        for (int n = 0; n < configurations; ++n) {
            const Eigen::VectorXd q = sample();
            const Eigen::Matrix<double, dof, 1> qk = q, qdot = rates();
            Eigen::Matrix<AD, dof, 1> qa;
            for (int j = 0; j < dof; ++j) qa[j] = AD(qk[j], dof, j);
            const auto value = [](const AD& x) { return x.value(); };
            for_each_target(targets, references, [&](const auto& t, const auto& reference) {
                const auto Xa = t.placement(qa, {});
                const auto X = Xa.unaryExpr(value).eval();
                const auto J = reference.jacobian(qk, {});
                const auto implied = implied_jacobian<dof>(
                    X, [&](int j) { return Xa.unaryExpr([j](const AD& x) { return x.derivatives()[j]; }).eval(); });
                columns.update(deviation(implied, J.topRows(implied.rows())) / std::max(1.0, X.cwiseAbs().maxCoeff()),
                               "d pose/position d q vs " + name_of(ir::KernelKind::jacobian, t), q);
                const auto J_dot =
                    t.jacobian(qa, {}).unaryExpr([&](const AD& x) { return x.derivatives().dot(qdot); }).eval();
                dot.update(deviation(reference.jacobian_dot_qdot(qk, qdot, {}), J_dot * qdot) /
                               std::max(1.0, J.cwiseAbs().maxCoeff()),
                           name_of(ir::KernelKind::jacobian_dot_qdot, t), q);
            });
        }
        report("AutoDiff derivatives of the pose/position kernels vs jacobian, relative", columns, 1e-12);
        report("AutoDiff sum_j dJ/dq_j qdot_j qdot vs jacobian_dot_qdot, relative", dot, 1e-12);
    }
}

}  // namespace kingen::kernel_tests
