// The IK solvers on generated kernels (UR5 tool0, Panda flange): success rates from random reachable
// targets and random starts within the joint limits, the pose at every reported convergence, tracking
// from a nearby start, and no allocation.
#include "panda.hpp"
#include "ur5.hpp"

#include "kingen/rt/ik.hpp"

#include "allocation_counter.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <random>
#include <string>

#ifndef KINGEN_GENERATED_FORMAT
#error "kingen_add_kinematics targets define KINGEN_GENERATED_FORMAT"
#endif
static_assert(KINGEN_GENERATED_FORMAT == ur5::kingen_generated_format && KINGEN_GENERATED_FORMAT == panda::kingen_generated_format);

using namespace kingen::rt;

namespace {

constexpr int targets = 1000;  // per robot and task

// A generated pose_and_jacobian_<frame> as an IK kernel, and its forward kinematics.
struct Ur5 {
    static constexpr int dof = ur5::dof;
    static constexpr const char* name = "UR5";
    static void kernel(const Eigen::Matrix<double, dof, 1>& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, dof>& J) {
        ur5::pose_and_jacobian_tool0(q, H, J);
    }
    static Eigen::Matrix4d pose(const Eigen::Matrix<double, dof, 1>& q) { return ur5::pose_tool0(q); }
    static JointLimits<dof> limits() { return joint_limits(ur5::lower_limits, ur5::upper_limits); }
};

struct Panda {
    static constexpr int dof = panda::dof;
    static constexpr const char* name = "Panda";
    static void kernel(const Eigen::Matrix<double, dof, 1>& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, dof>& J) {
        panda::pose_and_jacobian_flange(q, H, J);
    }
    static Eigen::Matrix4d pose(const Eigen::Matrix<double, dof, 1>& q) { return panda::pose_flange(q); }
    static JointLimits<dof> limits() { return joint_limits(panda::lower_limits, panda::upper_limits); }
};

template <int Dof>
Eigen::Matrix<double, Dof, 1> random_in(std::mt19937& engine, const JointLimits<Dof>& limits) {
    Eigen::Matrix<double, Dof, 1> q;
    for (int i = 0; i < Dof; ++i) q[i] = std::uniform_real_distribution<double>(limits.lower[i], limits.upper[i])(engine);
    return q;
}

enum class Task { pose, position };

struct Rate {
    int converged = 0;
    int worst_iterations = 0;
    long total_iterations = 0;
};

// Targets H(q_target) and starts, both uniform in the limits; every converged solution is checked.
template <class Robot>
Rate success_rate(Task task, const IkOptions& options, unsigned seed) {
    std::mt19937 engine(seed);
    const JointLimits<Robot::dof> limits = Robot::limits();
    Rate rate;
    for (int trial = 0; trial < targets; ++trial) {
        const Eigen::Matrix<double, Robot::dof, 1> q_target = random_in(engine, limits), q_start = random_in(engine, limits);
        const Eigen::Matrix4d H_target = Robot::pose(q_target);
        const IkResult<Robot::dof> result =
            task == Task::pose ? solve_pose_ik(Robot::kernel, H_target, q_start, limits, options)
                               : solve_position_ik(Robot::kernel, Eigen::Vector3d(H_target.topRightCorner<3, 1>()),
                                                   q_start, limits, options);
        REQUIRE(result.iterations <= options.max_iterations);
        REQUIRE((result.q.array() >= limits.lower.array()).all());
        REQUIRE((result.q.array() <= limits.upper.array()).all());
        if (result.status != IkStatus::converged) continue;
        ++rate.converged;
        rate.total_iterations += result.iterations;
        rate.worst_iterations = std::max(rate.worst_iterations, result.iterations);
        const Eigen::Matrix4d H = Robot::pose(result.q);
        INFO(Robot::name << " target " << trial);
        if (task == Task::pose)
            REQUIRE((H - H_target).cwiseAbs().maxCoeff() <= 1e-10);
        else
            REQUIRE((H - H_target).topRightCorner<3, 1>().cwiseAbs().maxCoeff() <= 1e-10);
    }
    std::printf("%-5s %-8s restarts %-3d max_iterations %d: %5.1f%% converged (%d of %d), mean %.1f, worst %d steps\n",
                Robot::name, task == Task::pose ? "pose" : "position", options.restarts, options.max_iterations,
                100.0 * rate.converged / targets, rate.converged, targets,
                rate.converged ? double(rate.total_iterations) / rate.converged : 0.0, rate.worst_iterations);
    return rate;
}

}  // namespace

TEMPLATE_TEST_CASE("random reachable targets from random starts: with restarts, >= 95% within 100 steps", "[ik]", Ur5,
                   Panda) {
    IkOptions options;  // max_iterations = 100
    options.restarts = 100;  // as many as the budget allows
    CHECK(success_rate<TestType>(Task::pose, options, 1).converged >= 0.95 * targets);
    CHECK(success_rate<TestType>(Task::position, options, 2).converged >= 0.99 * targets);
}

TEMPLATE_TEST_CASE("random reachable targets from random starts: one start, no restarts", "[ik]", Ur5, Panda) {
    // Plain LM from anywhere in the limits often ends in a local minimum at a joint limit; recorded, with a
    // floor well below the measured rate (about 50% for the pose, 80-90% for the position).
    const IkOptions options;
    CHECK(success_rate<TestType>(Task::pose, options, 3).converged >= 0.4 * targets);
    CHECK(success_rate<TestType>(Task::position, options, 4).converged >= 0.7 * targets);
}

TEMPLATE_TEST_CASE("tracking: from a start near the target, every solve converges in a few steps", "[ik]", Ur5, Panda) {
    std::mt19937 engine(5);
    const auto limits = TestType::limits();
    std::uniform_real_distribution<double> noise(-0.05, 0.05);
    int worst = 0;
    for (int trial = 0; trial < targets; ++trial) {
        // Targets away from the limits, so that the start near them is inside too.
        JointLimits<TestType::dof> inner = limits;
        inner.lower.array() += 0.1;
        inner.upper.array() -= 0.1;
        const Eigen::Matrix<double, TestType::dof, 1> q_target = random_in(engine, inner);
        const Eigen::Matrix<double, TestType::dof, 1> q_start =
            q_target + Eigen::Matrix<double, TestType::dof, 1>::NullaryExpr([&] { return noise(engine); });
        const auto result = solve_pose_ik(TestType::kernel, TestType::pose(q_target), q_start, limits);
        INFO(TestType::name << " target " << trial << " status " << to_string(result.status));
        REQUIRE(result.status == IkStatus::converged);
        CHECK(result.restarts == 0);
        worst = std::max(worst, result.iterations);
    }
    std::printf("%-5s tracking: all %d converged, worst %d steps\n", TestType::name, targets, worst);
    CHECK(worst <= 20);
}

TEMPLATE_TEST_CASE("a solve on a generated kernel allocates nothing, restarts included", "[ik]", Ur5, Panda) {
    std::mt19937 engine(6);
    const auto limits = TestType::limits();
    IkOptions options;
    options.restarts = 100;
    for (int trial = 0; trial < 100; ++trial) {
        const auto q_target = random_in(engine, limits), q_start = random_in(engine, limits);
        const Eigen::Matrix4d H_target = TestType::pose(q_target);
        const std::size_t before = kingen::rt::test::allocations();
        const auto result = solve_pose_ik(TestType::kernel, H_target, q_start, limits, options);
        CHECK(kingen::rt::test::allocations() == before);
        CHECK(result.iterations > 0);
    }
    // The counter does count: an Eigen heap vector (malloc through the wrapper), kept from being optimised away.
    const std::size_t before = kingen::rt::test::allocations();
    {
        Eigen::VectorXd heap(static_cast<Eigen::Index>(100 + engine() % 2));
        double* data = heap.data();
        asm volatile("" : : "g"(data) : "memory");
    }
    CHECK(kingen::rt::test::allocations() > before);
}
