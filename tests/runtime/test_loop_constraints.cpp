// Tests of loop_constraints.hpp: Φ against its definition and the lecture's parallelogram (Aufgabe 2.5),
// Φ_q and Φ̇_q q̇ against central differences, mobility, validation, and no allocation on the hot paths.
#include "kingen/rt/loop_constraints.hpp"

#include "allocation_counter.hpp"
#include "finite_differences.hpp"
#include "kingen/rt/forward_kinematics.hpp"
#include "kingen/rt/homogeneous.hpp"
#include "kingen/rt/rotation.hpp"
#include "test_loop_models.hpp"
#include "test_models.hpp"
#include "test_support.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

using namespace kingen::rt;
using namespace kingen::rt::test;

namespace {

std::vector<std::pair<std::string, Model>> loop_models() {
    return {{"parallelogram", Parallelogram{}.model()}, {"four-bar", FourBar{}.model()},
            {"five-bar", FiveBar{}.model()},           {"delta", Delta{}.model()},
            {"skew chain", skew_chain_with_loops()},   {"coupled arm", coupled_arm_with_loops()}};
}

Eigen::Matrix4d world_pose(const Model& model, const Eigen::VectorXd& q, int frame) { return pose(model, q, frame); }

Eigen::Vector3d end_position(const Model& model, const Eigen::VectorXd& q, const Loop::Endpoint& end) {
    return end.kind == Loop::End::frame ? Eigen::Vector3d(world_pose(model, q, end.index).topRightCorner<3, 1>())
                                        : position(model, q, end.index);
}

Eigen::Matrix3d end_rotation(const Model& model, const Eigen::VectorXd& q, const Loop::Endpoint& end) {
    const int frame = end.kind == Loop::End::frame ? end.index : model.points[end.index].frame;
    return world_pose(model, q, frame).topLeftCorner<3, 3>();
}

// w of R_bᵀ R_a, from the trace alone: cos(θ/2) >= 0.
double relative_w(const Model& model, const Eigen::VectorXd& q, const Loop& loop) {
    const Eigen::Matrix3d R = end_rotation(model, q, loop.b).transpose() * end_rotation(model, q, loop.a);
    return 0.5 * std::sqrt(std::max(0.0, 1.0 + R.trace()));
}

// The smallest w over the loops with orientation rows (1 if none): central differences across w = 0,
// where the sign convention makes Φ jump, are meaningless.
double smallest_w(const Model& model, const Eigen::VectorXd& q) {
    double smallest = 1.0;
    for (const Loop& loop : model.loops)
        if (std::any_of(loop.components.begin(), loop.components.end(), [](int c) { return c >= 3; }))
            smallest = std::min(smallest, relative_w(model, q, loop));
    return smallest;
}

// Φ by its definition, through a different route than the runtime: positions and rotations from the
// one-off pose/position, the vector part as vee(R − Rᵀ) / (4w) (R − Rᵀ = 2 sin θ S(u), w = cos(θ/2)).
Eigen::VectorXd reference_constraints(const Model& model, const Eigen::VectorXd& q) {
    Eigen::VectorXd phi(constraint_count(model));
    Eigen::Index row = 0;
    for (const Loop& loop : model.loops) {
        const Eigen::Matrix3d R_in = world_pose(model, q, loop.expressed_in).topLeftCorner<3, 3>();
        const Eigen::Vector3d position_rows =
            R_in.transpose() * (end_position(model, q, loop.a) - end_position(model, q, loop.b));
        const Eigen::Matrix3d R = end_rotation(model, q, loop.b).transpose() * end_rotation(model, q, loop.a);
        const Eigen::Vector3d orientation_rows = vee(R - R.transpose()) / (4.0 * relative_w(model, q, loop));
        for (const int c : loop.components) phi[row++] = c < 3 ? position_rows[c] : orientation_rows[c - 3];
    }
    return phi;
}

Eigen::MatrixXd difference_constraint_jacobian(const Model& model, const Eigen::VectorXd& q) {
    Eigen::MatrixXd D(constraint_count(model), model.dof());
    for (int j = 0; j < model.dof(); ++j) {
        const Eigen::VectorXd e = Eigen::VectorXd::Unit(model.dof(), j);
        D.col(j) = (constraints(model, q + step * e) - constraints(model, q - step * e)) / (2 * step);
    }
    return D;
}

// Random joint values with every relative rotation of an orientation loop at least 0.2 from w = 0.
Eigen::VectorXd random_q_away_from_flip(Random& random, const Model& model) {
    for (;;) {
        const Eigen::VectorXd q = random_q(random, model.dof());
        if (smallest_w(model, q) >= 0.2) return q;
    }
}

}  // namespace

TEST_CASE("Aufgabe 2.5: the parallelogram's Φ is the lecture's p_0^{G,4}, zero on phi2 = phi4 = pi - phi3",
          "[loop_constraints]") {
    const Parallelogram arm;
    const Model model = arm.model();
    const double l1 = arm.l1, l2 = arm.l2;
    Random random;
    for (int trial = 0; trial < 200; ++trial) {
        Eigen::VectorXd q = random_q(random, 4);
        const double p1 = q[0], p12 = q[0] + q[1], p123 = p12 + q[2], p1234 = p123 + q[3];
        const Eigen::Vector2d lecture(l1 * (std::cos(p1) + std::cos(p123)) + l2 * (std::cos(p12) + std::cos(p1234)),
                                      l1 * (std::sin(p1) + std::sin(p123)) + l2 * (std::sin(p12) + std::sin(p1234)));
        CHECK_THAT(constraints(model, q), IsNear(lecture, 1e-14));
        // On the family, closed for any phi1, phi3, with mobility 2 (phi1, phi3 remain free).
        q[1] = q[3] = pi - q[2];
        INFO("q = " << q.transpose());
        CHECK_THAT(constraints(model, q), IsNear(Eigen::Vector2d::Zero(), 1e-14));
        CHECK(mobility(model, q) == 2);
    }
}

TEST_CASE("Φ equals its definition: R_in^T (p_a - p_b) and the vector part of quat(R_b^T R_a), w >= 0",
          "[loop_constraints]") {
    for (const auto& [name, model] : loop_models()) {
        Random random;
        for (int trial = 0; trial < 100; ++trial) {
            const Eigen::VectorXd q = random_q_away_from_flip(random, model);
            INFO(name << ", q = " << q.transpose());
            CHECK_THAT(constraints(model, q), IsNear(reference_constraints(model, q), 1e-13));
        }
    }
}

TEST_CASE("Orientation rows are sin(theta/2) u, with the quaternion's sign chosen so that w >= 0",
          "[loop_constraints]") {
    // Frame a turns about u by q0 relative to world (b); past theta = pi the row flips to the shorter way round.
    const Eigen::Vector3d u = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
    Model model;
    model.joint_names = {"q0"};
    model.frames = {{"world", -1, {}}, {"a", 0, {rotation(u, joint(0))}}};
    model.loops = {{"weld", frame_end(1), frame_end(0), 0, {3, 4, 5}}};
    for (const double theta : {0.0, 0.4, -1.1, 2.9, 3.5, 5.0}) {
        INFO("theta = " << theta);
        CHECK_THAT(constraints(model, Eigen::VectorXd::Constant(1, theta)),
                   IsNear(std::sin(theta / 2) * (std::cos(theta / 2) >= 0 ? 1.0 : -1.0) * u, 1e-15));
    }
    // At alignment the Jacobian is ½ R_b^T (J_ω,a − J_ω,b): here ½ u.
    CHECK_THAT(constraint_jacobian(model, Eigen::VectorXd::Zero(1)), IsNear(0.5 * u, 1e-15));
}

TEST_CASE("Φ_q is the central difference of Φ", "[loop_constraints]") {
    // Φ is exact to rounding (|Φ| <~ 10): h = 1e-5 gives errors near 1e-10 (measured below 5e-10).
    constexpr double difference_tolerance = 1e-8;
    for (const auto& [name, model] : loop_models()) {
        Random random;
        for (int trial = 0; trial < 100; ++trial) {
            const Eigen::VectorXd q = random_q_away_from_flip(random, model);
            INFO(name << ", q = " << q.transpose());
            const Eigen::MatrixXd Phi_q = constraint_jacobian(model, q);
            CHECK_THAT(Phi_q, IsNear(difference_constraint_jacobian(model, q), difference_tolerance));
            // Φ and Φ_q together are the same numbers as apart.
            LoopData work(model);
            Eigen::VectorXd phi(constraint_count(model));
            Eigen::MatrixXd both(constraint_count(model), model.dof());
            constraints_and_jacobian(model, work, q, phi, both);
            CHECK(phi == constraints(model, q));
            CHECK(both == Phi_q);
        }
    }
}

TEST_CASE("Φ̇_q q̇ is the central difference of Φ_q along q̇ times q̇, and Φ's second difference",
          "[loop_constraints]") {
    // Φ_q is exact to rounding, so h = 3e-6 gives errors near 1e-9 (measured below 2e-9); the second
    // difference of Φ with h = 1e-4 is limited by rounding ~1e-16 |Φ| / h^2 (measured below 2e-6).
    constexpr double h = 3e-6, difference_tolerance = 1e-7;
    constexpr double h2 = 1e-4, second_difference_tolerance = 1e-5;
    for (const auto& [name, model] : loop_models()) {
        Random random;
        for (int trial = 0; trial < 100; ++trial) {
            const Eigen::VectorXd q = random_q_away_from_flip(random, model), qdot = random_qdot(random, model.dof());
            INFO(name << ", q = " << q.transpose() << ", qdot = " << qdot.transpose());
            const Eigen::VectorXd gamma = constraint_jacobian_dot_qdot(model, q, qdot);
            const Eigen::MatrixXd Phi_q_dot =
                (constraint_jacobian(model, q + h * qdot) - constraint_jacobian(model, q - h * qdot)) / (2 * h);
            CHECK_THAT(gamma, IsNear(Phi_q_dot * qdot, difference_tolerance));
            const Eigen::VectorXd phi_ddot =
                (constraints(model, q + h2 * qdot) - 2 * constraints(model, q) + constraints(model, q - h2 * qdot)) /
                (h2 * h2);
            CHECK_THAT(gamma, IsNear(phi_ddot, second_difference_tolerance));
        }
    }
}

TEST_CASE("Φ̇_q q̇ is quadratic in q̇", "[loop_constraints]") {
    for (const auto& [name, model] : loop_models()) {
        Random random;
        const Eigen::VectorXd q = random_q_away_from_flip(random, model), qdot = random_qdot(random, model.dof());
        INFO(name);
        CHECK(constraint_jacobian_dot_qdot(model, q, Eigen::VectorXd::Zero(model.dof())).isZero(0.0));
        CHECK_THAT(constraint_jacobian_dot_qdot(model, q, -3.0 * qdot),
                   IsNear(9.0 * constraint_jacobian_dot_qdot(model, q, qdot), 1e-12));
    }
}

TEST_CASE("Mobility is dof - rank Φ_q at assembled configurations", "[loop_constraints]") {
    // Four-bar at Drake's closed configuration: 3 joints, 2 independent rows.
    const double q_WA = std::atan2(std::sqrt(15.0), 1.0);
    CHECK(mobility(FourBar{}.model(), Eigen::Vector3d(q_WA, pi - q_WA, pi - q_WA)) == 1);
    // Delta at its symmetric pose: 12 joints, 9 rows.
    const Delta delta;
    const Model delta_model = delta.model();
    const Eigen::VectorXd q_delta = delta.symmetric_pose(0.5);
    CHECK_THAT(constraints(delta_model, q_delta), IsNear(Eigen::VectorXd::Zero(9), 1e-15));
    CHECK(mobility(delta_model, q_delta) == 3);
    // A tree has no loops: all its joints are free.
    CHECK(mobility(TowerCrane{}.model(), Eigen::VectorXd::Zero(5)) == 5);
    // The folded parallelogram (phi2 = phi4 = 0, phi3 = pi: every joint on the x axis) is on the family but
    // every column of Φ_q points along y: rank 1, mobility 3 (where the antiparallelogram branch meets it).
    const Model parallelogram = Parallelogram{}.model();
    const Eigen::Vector4d folded(0.0, 0.0, pi, 0.0);
    CHECK_THAT(constraints(parallelogram, folded), IsNear(Eigen::Vector2d::Zero(), 1e-15));
    CHECK(mobility(parallelogram, folded) == 3);
}

TEST_CASE("Loops are validated with messages that name the loop", "[loop_constraints]") {
    const Model good = skew_chain_with_loops();
    CHECK_NOTHROW(validate_loops(good));
    const auto fails = [&](const auto& change, const std::string& message) {
        Model bad = good;
        change(bad.loops[0]);
        INFO("expected: " << message);
        CHECK_THROWS_WITH(validate_loops(bad), Catch::Contains("loop 0 ('weld')") && Catch::Contains(message));
        CHECK_THROWS_AS(constraints(bad, Eigen::VectorXd::Zero(bad.dof())), std::invalid_argument);
    };
    fails([](Loop& loop) { loop.a.index = 9; }, "endpoint a frame 9");
    fails([](Loop& loop) { loop.b = point_end(3); }, "endpoint b point 3");
    fails([](Loop& loop) { loop.expressed_in = -1; }, "expressed in frame -1");
    fails([](Loop& loop) { loop.components = {0, 6}; }, "component 6 outside [0, 6)");
    fails([](Loop& loop) { loop.components = {1, 4, 1}; }, "component 1 twice");
    fails([](Loop& loop) { loop.a = point_end(0); }, "constrains orientation (component 3) but an endpoint is a point");
    CHECK_THROWS_WITH(constraints(good, Eigen::VectorXd::Zero(3)),
                      "constraints: q has 3 entries, but the model has 4 joints");
    CHECK_THROWS_WITH(constraint_jacobian_dot_qdot(good, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(5)),
                      "constraint_jacobian_dot_qdot: qdot has 5 entries, but the model has 4 joints");
}

TEST_CASE("constraint_count totals the loops' components; no loops give empty Φ", "[loop_constraints]") {
    CHECK(constraint_count(skew_chain_with_loops()) == 10);
    CHECK(constraint_count(Delta{}.model()) == 9);
    const Model tree = TwoLinkArm{}.model();
    CHECK(constraint_count(tree) == 0);
    CHECK(constraints(tree, Eigen::Vector2d(0.1, 0.2)).size() == 0);
    CHECK(constraint_jacobian(tree, Eigen::Vector2d(0.1, 0.2)).rows() == 0);
}

TEST_CASE("The loop hot paths allocate nothing", "[loop_constraints]") {
    for (const auto& [name, model] : loop_models()) {
        Random random;
        const Eigen::VectorXd q = random_q(random, model.dof()), qdot = random_qdot(random, model.dof());
        LoopData work(model);
        Eigen::VectorXd phi(constraint_count(model)), gamma(constraint_count(model));
        Eigen::MatrixXd Phi_q(constraint_count(model), model.dof());
        INFO(name);
        const std::size_t before = allocations();
        constraints(model, work, q, phi);
        constraint_jacobian(model, work, q, Phi_q);
        constraints_and_jacobian(model, work, q, phi, Phi_q);
        constraint_jacobian_dot_qdot(model, work, q, qdot, gamma);
        CHECK(allocations() == before);
        CHECK((phi.allFinite() && Phi_q.allFinite() && gamma.allFinite()));
    }
}
