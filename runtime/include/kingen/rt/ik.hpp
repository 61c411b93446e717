// Numeric inverse kinematics: damped least squares with adaptive damping (Levenberg-Marquardt), for the
// full pose or the position of one frame, within joint limits.
//
// The solvers are templates on the kernel they evaluate: any callable
//     kernel(const Eigen::Matrix<double, Dof, 1>& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, Dof>& J)
// that writes the frame's pose H_world^frame and its geometric Jacobian J = [J_v; J_omega] in world
// coordinates. A generated kernel is one lambda away:
//     auto kernel = [](const auto& q, auto& H, auto& J) { ur5::pose_and_jacobian_tool0(q, H, J); };
// and FrameKernel below is the numeric runtime as such a kernel (Dof = Eigen::Dynamic).
//
// With a fixed Dof the solvers allocate nothing and throw nothing themselves; with Eigen::Dynamic they
// allocate their workspace on entry, and the iterations allocate nothing.
#pragma once

#include "kingen/rt/data.hpp"
#include "kingen/rt/jacobian.hpp"  // Jacobian, Vector6d
#include "kingen/rt/model.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>

namespace kingen::rt {

enum class IkStatus {
    converged,        // |e| <= tolerance
    iteration_limit,  // max_iterations steps without converging
    singular,         // stalled, and no restarts left: a singularity or a local minimum of |e| (possibly
                      // pressed against joint limits), where no step of the free joints reduces |e|
};

constexpr const char* to_string(IkStatus status) noexcept {
    switch (status) {
        case IkStatus::converged: return "converged";
        case IkStatus::iteration_limit: return "iteration_limit";
        case IkStatus::singular: return "singular";
    }
    return "?";
}

struct IkOptions {
    int max_iterations = 100;  // steps (kernel evaluations after the first), accepted or not
    double tolerance = 1e-12;  // on |e|, e = [position error [m]; orientation error [rad]]
    double damping = 0.3;      // initial lambda in dq = J^T (J J^T + lambda^2 E)^-1 e, at every start
    double min_damping = 1e-9;
    double max_damping = 1e4;  // beyond it the solver is stalled
    double damping_decrease = 0.5;  // lambda *= this after a step that reduced |e|
    double damping_increase = 3.0;  // lambda *= this after a step that did not (the step is undone)
    // Stalled when |J_free^T e| <= gradient_tolerance |e|: no joint free to move reduces |e| to first order.
    double gradient_tolerance = 1e-8;
    // With restarts left, also start again when |e| has not fallen below stagnation_ratio times its value
    // stagnation_window steps before (0 turns this off).
    int stagnation_window = 5;
    double stagnation_ratio = 0.5;
    // When stalled, start again this many times from configurations drawn uniformly within the limits
    // (reproducibly from seed), all within the one max_iterations budget. 0 keeps the solution on the
    // branch of q_start, as tracking from the current configuration wants.
    int restarts = 0;
    std::uint64_t seed = 1;
};

// q is kept in [lower, upper] by projection (clamping) after every step.
template <int Dof>
struct JointLimits {
    Eigen::Matrix<double, Dof, 1> lower;
    Eigen::Matrix<double, Dof, 1> upper;
};

// From a generated header's arrays: joint_limits(ur5::lower_limits, ur5::upper_limits).
template <std::size_t N>
JointLimits<static_cast<int>(N)> joint_limits(const std::array<double, N>& lower,
                                              const std::array<double, N>& upper) noexcept {
    constexpr int n = static_cast<int>(N);
    return {Eigen::Map<const Eigen::Matrix<double, n, 1>>(lower.data()),
            Eigen::Map<const Eigen::Matrix<double, n, 1>>(upper.data())};
}

// No limits: (-inf, inf) for every joint.
template <int Dof>
JointLimits<Dof> unlimited(Eigen::Index dof = Dof) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {Eigen::Matrix<double, Dof, 1>::Constant(dof, -inf), Eigen::Matrix<double, Dof, 1>::Constant(dof, inf)};
}

template <int Dof>
struct IkResult {
    IkStatus status = IkStatus::iteration_limit;
    int iterations = 0;  // steps taken, accepted or not, over all starts
    int restarts = 0;    // starts after the first
    double error = std::numeric_limits<double>::infinity();  // |e| at q
    Eigen::Matrix<double, Dof, 1> q;                         // the best configuration found
};

// The rotation vector (axis times angle in [0, pi], world coordinates) of R_target R^T: the rotation that
// takes the orientation R onto R_target. Through the quaternion, so it stays accurate near 0 and near pi.
template <typename DerivedTarget, typename Derived>
Eigen::Vector3d orientation_error(const Eigen::MatrixBase<DerivedTarget>& R_target,
                                  const Eigen::MatrixBase<Derived>& R) noexcept {
    EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(DerivedTarget, 3, 3);
    EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(Derived, 3, 3);
    const Eigen::Matrix3d R_e = R_target * R.transpose();
    const Eigen::Quaterniond q_e(R_e);
    const double n = q_e.vec().norm();  // |sin(angle / 2)|
    if (n == 0.0) return Eigen::Vector3d::Zero();
    const double angle = 2.0 * std::atan2(n, std::abs(q_e.w()));
    return ((q_e.w() < 0.0 ? -angle : angle) / n) * q_e.vec();
}

// e = [d_target - d; orientation_error(R_target, R)]: the twist (per unit time) that moves H onto H_target,
// in the rows of a world-coordinate geometric Jacobian.
template <typename DerivedTarget, typename Derived>
Vector6d pose_error(const Eigen::MatrixBase<DerivedTarget>& H_target, const Eigen::MatrixBase<Derived>& H) noexcept {
    EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(DerivedTarget, 4, 4);
    EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(Derived, 4, 4);
    Vector6d e;
    e.head<3>() = H_target.template topRightCorner<3, 1>() - H.template topRightCorner<3, 1>();
    e.tail<3>() = orientation_error(H_target.template topLeftCorner<3, 3>(), H.template topLeftCorner<3, 3>());
    return e;
}

namespace detail {

// SplitMix64: a small, allocation-free generator for the restarts, reproducible from IkOptions::seed.
class RestartGenerator {
public:
    explicit RestartGenerator(std::uint64_t seed) noexcept : state_(seed) {}

    double uniform(double low, double high) noexcept {
        state_ += 0x9e3779b97f4a7c15ull;
        std::uint64_t z = state_;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        z ^= z >> 31;
        return low + (high - low) * (static_cast<double>(z >> 11) * 0x1.0p-53);
    }

private:
    std::uint64_t state_;
};

// Levenberg-Marquardt on the first Rows rows of the kernel's Jacobian; error(H) gives those rows of e.
// Holds the workspace: the current configuration (in the result) and a trial one, and the best one seen.
template <int Rows, int Dof, typename Kernel, typename Error>
class IkSolver {
public:
    using Vector = Eigen::Matrix<double, Dof, 1>;

    IkSolver(Kernel& kernel, const Error& error, const Vector& q_start, const JointLimits<Dof>& limits,
             const IkOptions& options)
        : kernel_(kernel), error_(error), q_start_(q_start), limits_(limits), options_(options), n_(q_start.size()),
          J_(6, n_), J_trial_(6, n_), q_trial_(n_), dq_(n_), gradient_(n_), q_best_(n_), J_free_(Rows, n_),
          random_(options.seed) {
        result_.q.resize(n_);
    }

    IkResult<Dof> solve() {
        result_.q = q_start_.cwiseMax(limits_.lower).cwiseMin(limits_.upper);
        start();
        q_best_ = result_.q;
        error_best_ = result_.error;
        for (;;) {
            remember_best();
            if (result_.error <= options_.tolerance) return finish(IkStatus::converged);  // never for a NaN error
            if (result_.iterations >= options_.max_iterations) return finish_at_best(IkStatus::iteration_limit);
            ++result_.iterations;
            compute_step();
            const bool stalled = stationary() || !try_step();
            const bool stagnating = window_stagnated();
            if (stalled || (stagnating && result_.restarts < options_.restarts)) {
                if (result_.restarts >= options_.restarts) return finish_at_best(IkStatus::singular);
                restart();
            }
        }
    }

private:
    using Jac = Eigen::Matrix<double, 6, Dof>;
    using Task = Eigen::Matrix<double, Rows, 1>;

    // Evaluates the kernel at result_.q, with the initial damping and a new stagnation window.
    void start() {
        kernel_(result_.q, H_, J_);
        e_ = error_(H_);
        result_.error = e_.norm();
        lambda_ = options_.damping;
        begin_window();
    }

    void begin_window() {
        window_start_ = result_.iterations;
        window_error_ = result_.error;
    }

    void remember_best() {
        if (!(result_.error < error_best_)) return;
        q_best_ = result_.q;
        error_best_ = result_.error;
    }

    // The damped least-squares step; a joint at a limit that the step would push further out is held
    // (its column taken out of J) and the step recomputed, so that the other joints make up for it.
    void compute_step() {
        J_free_ = J_.template topRows<Rows>();
        for (Eigen::Index pass = 0; pass <= n_; ++pass) {
            damped_step();
            if (!hold_pushed_out_joints()) break;
        }
    }

    // dq = J_free^T (J_free J_free^T + lambda^2 E)^-1 e.
    void damped_step() {
        A_.noalias() = J_free_.lazyProduct(J_free_.transpose());
        A_.diagonal().array() += lambda_ * lambda_;
        ldlt_.compute(A_);
        y_ = ldlt_.solve(e_);
        dq_.noalias() = J_free_.transpose().lazyProduct(y_);
    }

    // Takes the columns of the joints that dq pushes out of their limits out of J_free; whether there was one.
    bool hold_pushed_out_joints() {
        bool held = false;
        for (Eigen::Index i = 0; i < n_; ++i) {
            if (pushed_out(i) && J_free_.col(i).any()) {
                J_free_.col(i).setZero();
                held = true;
            }
        }
        return held;
    }

    bool pushed_out(Eigen::Index i) const {
        return (result_.q[i] <= limits_.lower[i] && dq_[i] < 0.0) || (result_.q[i] >= limits_.upper[i] && dq_[i] > 0.0);
    }

    // |e|^2 is stationary for the joints free to move: a singularity, or a local minimum within the limits.
    bool stationary() {
        gradient_.noalias() = J_free_.transpose().lazyProduct(e_);
        return !(gradient_.norm() > options_.gradient_tolerance * result_.error);
    }

    // Takes q + dq (projected into the limits) if it reduces |e|; else keeps q and damps more. False when
    // the damping has grown beyond max_damping: no damping makes a step reduce |e|.
    bool try_step() {
        q_trial_ = (result_.q + dq_).cwiseMax(limits_.lower).cwiseMin(limits_.upper);
        kernel_(q_trial_, H_trial_, J_trial_);
        e_trial_ = error_(H_trial_);
        const double error_trial = e_trial_.norm();
        if (error_trial < result_.error) {
            accept_trial(error_trial);
            return true;
        }
        lambda_ *= options_.damping_increase;
        return lambda_ <= options_.max_damping;
    }

    void accept_trial(double error_trial) {
        result_.q.swap(q_trial_);
        J_.swap(J_trial_);
        H_ = H_trial_;
        e_ = e_trial_;
        result_.error = error_trial;
        lambda_ = std::max(lambda_ * options_.damping_decrease, options_.min_damping);
    }

    // At the end of a stagnation window: whether |e| did not fall below stagnation_ratio times its value at
    // the window's start; the next window begins.
    bool window_stagnated() {
        if (options_.stagnation_window <= 0 || result_.iterations - window_start_ < options_.stagnation_window)
            return false;
        const bool stagnating = !(result_.error <= options_.stagnation_ratio * window_error_);
        begin_window();
        return stagnating;
    }

    // Starts again from a random configuration in the limits.
    void restart() {
        ++result_.restarts;
        for (Eigen::Index i = 0; i < n_; ++i) result_.q[i] = random_joint(i);
        start();
    }

    // Uniform in joint i's limits, or within pi of q_start where it has none.
    double random_joint(Eigen::Index i) {
        constexpr double pi = 3.141592653589793238462643383279502884;
        const double low = std::isfinite(limits_.lower[i]) ? limits_.lower[i] : q_start_[i] - pi;
        const double high = std::isfinite(limits_.upper[i]) ? limits_.upper[i] : q_start_[i] + pi;
        return std::min(std::max(random_.uniform(low, high), limits_.lower[i]), limits_.upper[i]);
    }

    IkResult<Dof> finish(IkStatus status) {
        result_.status = status;
        return std::move(result_);
    }

    // Not converged: report the best configuration seen.
    IkResult<Dof> finish_at_best(IkStatus status) {
        result_.q.swap(q_best_);
        result_.error = error_best_;
        return finish(status);
    }

    Kernel& kernel_;
    const Error& error_;
    const Vector& q_start_;
    const JointLimits<Dof>& limits_;
    const IkOptions& options_;
    const Eigen::Index n_;

    IkResult<Dof> result_;
    Eigen::Matrix4d H_, H_trial_;
    Jac J_, J_trial_;
    Task e_, e_trial_, y_;
    Vector q_trial_, dq_, gradient_, q_best_;
    double error_best_ = std::numeric_limits<double>::infinity();
    Eigen::Matrix<double, Rows, Dof> J_free_;
    Eigen::Matrix<double, Rows, Rows> A_;
    Eigen::LDLT<Eigen::Matrix<double, Rows, Rows>> ldlt_;
    RestartGenerator random_;
    double lambda_ = 0.0;
    int window_start_ = 0;      // the step at which the current stagnation window began
    double window_error_ = 0.0;  // |e| then
};

template <int Rows, int Dof, typename Kernel, typename Error>
IkResult<Dof> solve_ik(Kernel& kernel, const Error& error, const Eigen::Matrix<double, Dof, 1>& q_start,
                       const JointLimits<Dof>& limits, const IkOptions& options) {
    assert(limits.lower.size() == q_start.size() && limits.upper.size() == q_start.size());
    assert((limits.lower.array() <= limits.upper.array()).all());
    assert(options.max_iterations >= 0 && options.restarts >= 0 && options.damping > 0.0 &&
           options.damping_decrease < 1.0 && options.damping_increase > 1.0);
    return IkSolver<Rows, Dof, Kernel, Error>(kernel, error, q_start, limits, options).solve();
}

}  // namespace detail

// Finds q in the limits with kernel's H(q) = H_target, from q_start (projected into the limits first).
template <int Dof, typename Kernel>
IkResult<Dof> solve_pose_ik(Kernel&& kernel, const Eigen::Matrix4d& H_target, const Eigen::Matrix<double, Dof, 1>& q_start,
                            const JointLimits<Dof>& limits, const IkOptions& options = {}) {
    const auto error = [&H_target](const Eigen::Matrix4d& H) { return pose_error(H_target, H); };
    return detail::solve_ik<6>(kernel, error, q_start, limits, options);
}

// Finds q in the limits with the frame's origin at p_target (any orientation), from q_start; uses the
// J_v rows of the kernel's Jacobian.
template <int Dof, typename Kernel>
IkResult<Dof> solve_position_ik(Kernel&& kernel, const Eigen::Vector3d& p_target,
                                const Eigen::Matrix<double, Dof, 1>& q_start, const JointLimits<Dof>& limits,
                                const IkOptions& options = {}) {
    const auto error = [&p_target](const Eigen::Matrix4d& H) -> Eigen::Vector3d {
        return p_target - H.topRightCorner<3, 1>();
    };
    return detail::solve_ik<3>(kernel, error, q_start, limits, options);
}

// The numeric runtime as an IK kernel: the pose and world Jacobian of one frame, evaluated by
// forward_kinematics and frame_jacobian into a Data allocated once, here. Calls allocate nothing.
// Holds a reference to the model, which must outlive it.
class FrameKernel {
public:
    // Throws std::invalid_argument if the model is invalid or the frame index is out of range.
    FrameKernel(const Model& model, int frame);

    // q.size() == dof() and J.cols() == dof() are only asserted.
    void operator()(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Matrix4d& H, Eigen::Ref<Jacobian> J);

    int dof() const { return model_->dof(); }
    int frame() const { return frame_; }

private:
    const Model* model_;
    Data data_;
    int frame_;
};

}  // namespace kingen::rt
