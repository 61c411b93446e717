// Tests of velocity.hpp: the composed velocities equal the Jacobians times qdot and the finite
// differences of forward kinematics (S(omega) = Rdot R^T, pdot), and the two-link arm's closed forms.
#include "kingen/rt/velocity.hpp"

#include "allocation_counter.hpp"
#include "finite_differences.hpp"
#include "test_models.hpp"
#include "test_support.hpp"

#include <cmath>

using namespace kingen::rt;
using namespace kingen::rt::test;

TEST_CASE("Aufgabe 2.4: the two-link arm turns at phi1dot + phi2dot about x and c2 moves by (2.42)", "[velocity]") {
    const TwoLinkArm arm;
    const Model model = arm.model();
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Vector2d q(random.angle(), random.angle()), qdot(random.uniform(-2, 2), random.uniform(-2, 2));
        const double s1 = std::sin(q[0]), c1 = std::cos(q[0]), s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
        const double w12 = qdot[0] + qdot[1];
        CHECK_THAT(angular_velocity(model, q, qdot, model.frame_index("ee")), IsNear(Eigen::Vector3d(w12, 0, 0)));
        const Eigen::Vector3d c2_dot(0, -arm.l1 * s1 * qdot[0] - arm.lc2 * s12 * w12,
                                     arm.l1 * c1 * qdot[0] + arm.lc2 * c12 * w12);
        CHECK_THAT(point_velocity(model, q, qdot, model.point_index("c2")), IsNear(c2_dot));
    }
}

TEST_CASE("the composed velocities equal J qdot", "[velocity]") {
    // Independent sums of the same terms: measured within 4e-15.
    constexpr double rounding = 1e-13;
    for (const auto& [name, model] : test_models()) {
        Random random;
        for (int trial = 0; trial < 50; ++trial) {
            const Eigen::VectorXd q = random_q(random, model.dof()), qdot = random_qdot(random, model.dof());
            for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
                INFO(name << ", frame " << model.frames[f].name);
                const Jacobian J = jacobian(model, q, f);
                CHECK_THAT(angular_velocity(model, q, qdot, f), IsNear(J.bottomRows<3>() * qdot, rounding));
                CHECK_THAT(origin_velocity(model, q, qdot, f), IsNear(J.topRows<3>() * qdot, rounding));
            }
            for (int p = 0; p < static_cast<int>(model.points.size()); ++p) {
                INFO(name << ", point " << model.points[p].name);
                CHECK_THAT(point_velocity(model, q, qdot, p),
                           IsNear(point_jacobian(model, q, p).topRows<3>() * qdot, rounding));
            }
        }
    }
}

TEST_CASE("S(omega) is Rdot R^T and the velocities are pdot, by central differences", "[velocity]") {
    // Step 1e-5 along qdot (|qdot| up to 2): measured within 3e-9.
    constexpr double difference_tolerance = 2e-8;
    for (const auto& [name, model] : test_models()) {
        Random random;
        for (int trial = 0; trial < 50; ++trial) {
            const Eigen::VectorXd q = random_q(random, model.dof()), qdot = random_qdot(random, model.dof());
            for (const Target target : targets(model)) {
                INFO(name << ", " << describe(model, target));
                const Eigen::Matrix4d H = placement(model, q, target), H_dot = placement_rate(model, q, qdot, target);
                const Eigen::Vector3d p_dot = H_dot.topRightCorner<3, 1>();
                if (target.point) {
                    CHECK_THAT(point_velocity(model, q, qdot, target.index), IsNear(p_dot, difference_tolerance));
                } else {
                    CHECK_THAT(skew(angular_velocity(model, q, qdot, target.index)),
                               IsNear(H_dot.topLeftCorner<3, 3>() * H.topLeftCorner<3, 3>().transpose(),
                                      difference_tolerance));
                    CHECK_THAT(origin_velocity(model, q, qdot, target.index), IsNear(p_dot, difference_tolerance));
                }
            }
        }
    }
}

TEST_CASE("the velocities allocate nothing", "[velocity]") {
    const Model model = TowerCrane{}.model();
    Random random;
    const Eigen::VectorXd q = random_q(random, model.dof()), qdot = random_qdot(random, model.dof());
    const std::size_t before = allocations();
    const Eigen::Vector3d sum = angular_velocity(model, q, qdot, 4) + origin_velocity(model, q, qdot, 4);
    CHECK(allocations() == before);
    CHECK(sum.allFinite());
    const Model arm = TwoLinkArm{}.model();
    const Eigen::Vector2d q2(0.3, -0.4), qdot2(1.0, 2.0);
    const std::size_t again = allocations();
    const Eigen::Vector3d p_dot = point_velocity(arm, q2, qdot2, 1);
    CHECK(allocations() == again);
    CHECK(p_dot.allFinite());
}
