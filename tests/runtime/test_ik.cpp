// Tests of ik.hpp with the runtime as the kernel (FrameKernel): the pose error, the solvers' statuses,
// joint limits, success rates on a UR5 built from its DH table, and no allocation for a fixed dof.
// tests/ik/ runs the same solvers on generated UR5 and Panda kernels.
#include "kingen/rt/ik.hpp"

#include "kingen/rt/forward_kinematics.hpp"
#include "kingen/rt/jacobian.hpp"
#include "kingen/rt/rotation.hpp"

#include "allocation_counter.hpp"
#include "test_models.hpp"
#include "test_support.hpp"

#include <array>
#include <cstdio>
#include <stdexcept>

using namespace kingen::rt;
using namespace kingen::rt::test;

namespace {

// The UR5 from the maker's standard DH table (as specs/ur5.yaml): frame i is Rz(q_i) Tz(d) Tx(a) Rx(alpha).
Model ur5_model() {
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), z = Eigen::Vector3d::UnitZ();
    const std::array<double, 6> d = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
    const std::array<double, 6> a = {0, -0.425, -0.39225, 0, 0, 0};
    const std::array<double, 6> alpha = {pi / 2, 0, 0, pi / 2, -pi / 2, 0};
    Model m;
    m.frames = {{"world", -1, {}}};
    for (int i = 0; i < 6; ++i) {
        m.joint_names.push_back("q" + std::to_string(i + 1));
        m.frames.push_back({"link" + std::to_string(i + 1), i,
                            {rotation(z, joint(i)), translation(z, constant(d[i])), translation(x, constant(a[i])),
                             rotation(x, constant(alpha[i]))}});
    }
    return m;
}

constexpr int ur5_tool = 6;
const std::array<double, 6> ur5_lower = {-2 * pi, -2 * pi, -pi, -2 * pi, -2 * pi, -2 * pi};
const std::array<double, 6> ur5_upper = {2 * pi, 2 * pi, pi, 2 * pi, 2 * pi, 2 * pi};

template <int Dof>
Eigen::Matrix<double, Dof, 1> random_in(Random& random, const JointLimits<Dof>& limits) {
    Eigen::Matrix<double, Dof, 1> q(limits.lower.size());
    for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = random.uniform(limits.lower[i], limits.upper[i]);
    return q;
}

double deviation(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) { return (a - b).cwiseAbs().maxCoeff(); }
Eigen::Vector3d position_of(const Eigen::Matrix4d& H) { return H.topRightCorner<3, 1>(); }

}  // namespace

TEST_CASE("orientation_error is the rotation vector of R_target R^T, also near 0 and pi", "[ik]") {
    Random random;
    for (int trial = 0; trial < 200; ++trial) {
        const Eigen::Matrix3d R = rotation_about(random.unit_vector(), random.angle());
        const Eigen::Vector3d axis = random.unit_vector();
        for (const double angle : {random.uniform(0, pi), 1e-9, 1e-15, pi - 1e-7, pi - 1e-12}) {
            INFO("angle " << angle);
            const Eigen::Matrix3d R_target = rotation_about(axis, angle) * R;
            const double tol = angle > 3 ? 1e-7 : 1e-12;  // near pi the angle is ill-conditioned in R
            CHECK_THAT(orientation_error(R_target, R), IsNear(angle * axis, tol));
        }
        CHECK_THAT(orientation_error(R, R), IsNear(Eigen::Vector3d::Zero(), 1e-15));  // R R^T = E to rounding
        CHECK(orientation_error(Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()) == Eigen::Vector3d::Zero());
    }
}

TEST_CASE("pose_error stacks the position difference and the orientation error", "[ik]") {
    Random random;
    const Eigen::Matrix3d R = rotation_about(random.unit_vector(), 0.7);
    const Eigen::Vector3d w = 0.3 * random.unit_vector();
    const Eigen::Vector3d d = random.vector(), delta = random.vector();
    const Eigen::Matrix4d H = homogeneous(R, d), H_target = homogeneous(rotation_about(w.normalized(), 0.3) * R, d + delta);
    const Vector6d e = pose_error(H_target, H);
    CHECK_THAT(Eigen::Vector3d(e.head<3>()), IsNear(delta));
    CHECK_THAT(Eigen::Vector3d(e.tail<3>()), IsNear(w, 1e-13));
}

TEST_CASE("FrameKernel evaluates the frame's pose and world Jacobian, and checks its arguments", "[ik]") {
    const Model model = ur5_model();
    FrameKernel kernel(model, ur5_tool);
    CHECK(kernel.dof() == 6);
    Random random;
    const Eigen::VectorXd q = Eigen::VectorXd::NullaryExpr(6, [&] { return random.angle(); });
    Eigen::Matrix4d H;
    Jacobian J(6, 6);
    kernel(q, H, J);
    CHECK(H == pose(model, q, ur5_tool));
    CHECK(J == jacobian(model, q, ur5_tool));
    CHECK_THROWS_AS(FrameKernel(model, 7), std::invalid_argument);
    Model broken = model;
    broken.frames[2].parent = 5;
    CHECK_THROWS_AS(FrameKernel(broken, 1), std::invalid_argument);
}

TEST_CASE("a two-link arm reaches a point in its plane within its limits", "[ik]") {
    const Model model = TwoLinkArm{}.model();  // l1 = 1.3, l2 = 0.9, in the y-z plane
    const int ee = model.frame_index("ee");
    const JointLimits<Eigen::Dynamic> limits{Eigen::Vector2d(-pi, 0.0), Eigen::Vector2d(pi, pi)};  // elbow up only
    const Eigen::Vector3d target(0, 1.1, 1.2);
    const auto result = solve_position_ik(FrameKernel(model, ee), target, Eigen::VectorXd(Eigen::Vector2d(0.1, -0.5)), limits);
    CHECK(result.status == IkStatus::converged);
    CHECK(result.error <= 1e-12);
    CHECK(result.iterations > 0);
    CHECK(result.iterations < 30);
    CHECK(result.q[1] >= 0.0);
    CHECK_THAT(position_of(pose(model, result.q, ee)), IsNear(target, 1e-12));
}

TEST_CASE("unreachable targets end without converging, at the best configuration in the limits", "[ik]") {
    const Model model = TwoLinkArm{}.model();
    const int ee = model.frame_index("ee");
    const auto limits = unlimited<Eigen::Dynamic>(2);
    FrameKernel kernel(model, ee);
    // 3 m away, the arm reaches 2.2 m: the best is stretched out towards it, where J loses rank.
    const auto far = solve_position_ik(kernel, Eigen::Vector3d(0, 3, 0), Eigen::VectorXd(Eigen::Vector2d(0.4, 0.3)), limits);
    CHECK(far.status == IkStatus::singular);
    CHECK(far.error == Approx(0.8).margin(1e-6));
    CHECK(far.iterations < 100);
    // Out of the plane x = 0: no joint moves the point in x.
    const auto off = solve_position_ik(kernel, Eigen::Vector3d(0.5, 1.0, 1.0), Eigen::VectorXd(Eigen::Vector2d(0.4, 0.3)), limits);
    CHECK(off.status == IkStatus::singular);
    CHECK(off.error == Approx(0.5).margin(1e-6));

    // The budget: one step, not enough.
    IkOptions one_step;
    one_step.max_iterations = 1;
    const auto cut = solve_position_ik(kernel, Eigen::Vector3d(0, 1.1, 1.2), Eigen::VectorXd(Eigen::Vector2d(0.4, 0.3)), limits, one_step);
    CHECK(cut.status == IkStatus::iteration_limit);
    CHECK(cut.iterations == 1);

    // Already there: no step at all.
    const Eigen::VectorXd q0 = Eigen::Vector2d(0.2, 0.9);
    const auto there = solve_pose_ik(kernel, pose(model, q0, ee), q0, limits);
    CHECK(there.status == IkStatus::converged);
    CHECK(there.iterations == 0);
    CHECK(there.q == q0);
}

TEST_CASE("a start outside the limits is projected into them; q never leaves them", "[ik]") {
    const Model model = ur5_model();
    const auto limits = joint_limits(ur5_lower, ur5_upper);
    FrameKernel kernel(model, ur5_tool);
    Random random;
    for (int trial = 0; trial < 50; ++trial) {
        const Eigen::Matrix<double, 6, 1> q_target = random_in(random, limits);
        Eigen::Matrix<double, 6, 1> q_start = random_in(random, limits);
        q_start[2] = 5.0;  // beyond pi
        IkOptions options;
        options.max_iterations = 3;
        const auto result = solve_pose_ik(kernel, pose(model, q_target, ur5_tool), q_start, limits, options);
        CHECK((result.q.array() >= limits.lower.array()).all());
        CHECK((result.q.array() <= limits.upper.array()).all());
    }
}

TEST_CASE("UR5 from its DH table through the runtime: random reachable poses and positions", "[ik]") {
    const Model model = ur5_model();
    const auto limits = joint_limits(ur5_lower, ur5_upper);
    FrameKernel kernel(model, ur5_tool);
    IkOptions options;  // 100 steps
    options.restarts = 100;
    Random random;
    constexpr int trials = 200;
    int pose_converged = 0, position_converged = 0;
    for (int trial = 0; trial < trials; ++trial) {
        const Eigen::Matrix<double, 6, 1> q_target = random_in(random, limits), q_start = random_in(random, limits);
        const Eigen::Matrix4d H_target = pose(model, q_target, ur5_tool);
        const auto full = solve_pose_ik(kernel, H_target, q_start, limits, options);
        const auto point = solve_position_ik(kernel, position_of(H_target), q_start, limits, options);
        if (full.status == IkStatus::converged) {
            ++pose_converged;
            CHECK(deviation(pose(model, full.q, ur5_tool), H_target) <= 1e-10);
        }
        if (point.status == IkStatus::converged) {
            ++position_converged;
            CHECK_THAT(position_of(pose(model, point.q, ur5_tool)), IsNear(position_of(H_target), 1e-10));
        }
    }
    std::printf("runtime UR5 IK, %d targets, 100 steps: pose %d, position %d converged\n", trials, pose_converged,
                position_converged);
    CHECK(pose_converged >= 0.95 * trials);
    CHECK(position_converged >= 0.99 * trials);
}

TEST_CASE("a solve through a fixed-size FrameKernel call allocates nothing", "[ik]") {
    const Model model = ur5_model();
    const auto limits = joint_limits(ur5_lower, ur5_upper);
    FrameKernel kernel(model, ur5_tool);
    IkOptions options;
    options.restarts = 10;
    Random random;
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::Matrix<double, 6, 1> q_target = random_in(random, limits), q_start = random_in(random, limits);
        const Eigen::Matrix4d H_target = pose(model, q_target, ur5_tool);
        const std::size_t before = allocations();
        const IkResult<6> result = solve_pose_ik(kernel, H_target, q_start, limits, options);
        CHECK(allocations() == before);
        CHECK(result.iterations > 0);
    }
}

TEST_CASE("rt::pose and rt::jacobian in a lambda are a kernel too", "[ik]") {
    const Model model = ur5_model();
    const auto kernel = [&model](const Eigen::VectorXd& q, Eigen::Matrix4d& H, Jacobian& J) {
        H = pose(model, q, ur5_tool);
        J = jacobian(model, q, ur5_tool);
    };
    const Eigen::VectorXd q_target = (Eigen::VectorXd(6) << 0.3, -1.2, 1.4, -1.6, -1.5, 0.2).finished();
    const Eigen::VectorXd q_start = q_target + Eigen::VectorXd::Constant(6, 0.2);
    const auto result = solve_pose_ik(kernel, pose(model, q_target, ur5_tool), q_start, unlimited<Eigen::Dynamic>(6));
    CHECK(result.status == IkStatus::converged);
    CHECK_THAT(result.q, IsNear(q_target, 1e-10));  // near the start, the same branch
}
