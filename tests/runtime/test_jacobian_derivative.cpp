// Tests of jacobian_derivative.hpp: the two-link arm's closed form and central differences of the
// runtime's Jacobian along qdot, for every frame and point of every test model.
#include "kingen/rt/jacobian_derivative.hpp"

#include "allocation_counter.hpp"
#include "finite_differences.hpp"
#include "test_models.hpp"
#include "test_support.hpp"

#include <cmath>

using namespace kingen::rt;
using namespace kingen::rt::test;

namespace {

Vector6d jacobian_dot_qdot_of(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                              Target target) {
    return target.point ? point_jacobian_dot_qdot(model, q, qdot, target.index)
                        : frame_jacobian_dot_qdot(model, q, qdot, target.index);
}

}  // namespace

TEST_CASE("Aufgabe 2.4: the two-link arm's tip bias acceleration is d^2/dt^2 of (2.33) at qddot = 0",
          "[jacobian_derivative]") {
    const TwoLinkArm arm;
    const Model model = arm.model();
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Vector2d q(random.angle(), random.angle()), qdot(random.uniform(-2, 2), random.uniform(-2, 2));
        const double s1 = std::sin(q[0]), c1 = std::cos(q[0]), s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
        const double w1 = qdot[0], w12 = qdot[0] + qdot[1];
        Vector6d expected;
        expected << 0, -arm.l1 * c1 * w1 * w1 - arm.l2 * c12 * w12 * w12,  //
            -arm.l1 * s1 * w1 * w1 - arm.l2 * s12 * w12 * w12,             //
            0, 0, 0;                                                       // planar: omega stays along x
        CHECK_THAT(frame_jacobian_dot_qdot(model, q, qdot, model.frame_index("ee")), IsNear(expected, 1e-13));
    }
}

TEST_CASE("Jdot qdot is the central difference (J(q + h qdot) - J(q - h qdot)) / 2h times qdot",
          "[jacobian_derivative]") {
    // J is exact to rounding, so h = 3e-6 balances truncation against rounding: measured below 2e-9.
    constexpr double h = 3e-6, difference_tolerance = 1e-7;
    for (const auto& [name, model] : test_models()) {
        Random random;
        for (int trial = 0; trial < 50; ++trial) {
            const Eigen::VectorXd q = random_q(random, model.dof()), qdot = random_qdot(random, model.dof());
            for (const Target target : targets(model)) {
                INFO(name << ", " << describe(model, target) << ", q = " << q.transpose()
                          << ", qdot = " << qdot.transpose());
                const Jacobian J_dot =
                    (jacobian_of(model, q + h * qdot, target) - jacobian_of(model, q - h * qdot, target)) / (2 * h);
                CHECK_THAT(jacobian_dot_qdot_of(model, q, qdot, target), IsNear(J_dot * qdot, difference_tolerance));
            }
        }
    }
}

TEST_CASE("Jdot qdot is quadratic in qdot", "[jacobian_derivative]") {
    for (const auto& [name, model] : test_models()) {
        Random random;
        const Eigen::VectorXd q = random_q(random, model.dof()), qdot = random_qdot(random, model.dof());
        for (const Target target : targets(model)) {
            INFO(name << ", " << describe(model, target));
            CHECK(jacobian_dot_qdot_of(model, q, Eigen::VectorXd::Zero(model.dof()), target) == Vector6d::Zero());
            CHECK_THAT(jacobian_dot_qdot_of(model, q, -3.0 * qdot, target),
                       IsNear(9.0 * jacobian_dot_qdot_of(model, q, qdot, target), 1e-12));
        }
    }
}

TEST_CASE("Jdot qdot allocates nothing", "[jacobian_derivative]") {
    const Model model = CoupledArm{}.model();
    Random random;
    const Eigen::VectorXd q = random_q(random, model.dof()), qdot = random_qdot(random, model.dof());
    Vector6d sum = Vector6d::Zero();
    const std::size_t before = allocations();
    for (const Target target : {Target{false, 4}, Target{false, 5}, Target{true, 0}, Target{true, 1}})
        sum += jacobian_dot_qdot_of(model, q, qdot, target);
    CHECK(allocations() == before);
    CHECK(sum.allFinite());
}
