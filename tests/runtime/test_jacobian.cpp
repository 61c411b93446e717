// Tests of jacobian.hpp: the lecture's closed form (Aufgabe 2.4), central differences of forward
// kinematics on every test model, coupled joints, zero columns, and the allocation-free hot path.
#include "kingen/rt/jacobian.hpp"

#include "allocation_counter.hpp"
#include "finite_differences.hpp"
#include "test_models.hpp"
#include "test_support.hpp"

#include <Eigen/LU>  // determinant

#include <cmath>
#include <set>
#include <stdexcept>

using namespace kingen::rt;
using namespace kingen::rt::test;
using Catch::Matchers::Contains;

namespace {

// Central differences with step 1e-5 of entries up to ~5: measured deviations below 3e-10.
constexpr double difference_tolerance = 1e-8;

// The joints with a term in some motion on the path from the world to the frame.
std::set<int> joints_moving(const Model& model, int frame) {
    std::set<int> joints;
    for (int f = frame; f > 0; f = model.frames[f].parent)
        for (const Motion& motion : model.frames[f].motions)
            for (const auto& [joint, coefficient] : motion.amount.terms) joints.insert(joint);
    return joints;
}

}  // namespace

TEST_CASE("Aufgabe 2.4: the two-link arm's tip Jacobian is the closed form", "[jacobian]") {
    const TwoLinkArm arm;
    const Model model = arm.model();
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Vector2d q(random.angle(), random.angle());
        const double s1 = std::sin(q[0]), c1 = std::cos(q[0]), s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
        Jacobian expected(6, 2);
        expected << 0, 0,                                                //
            -arm.l1 * s1 - arm.l2 * s12, -arm.l2 * s12,                  //
            arm.l1 * c1 + arm.l2 * c12, arm.l2 * c12,                    //
            1, 1,                                                        //
            0, 0,                                                        //
            0, 0;
        const Jacobian J = jacobian(model, q, model.frame_index("ee"));
        CHECK_THAT(J, IsNear(expected));
        // The 2x2 block of the rows y, z: det = l1 l2 sin(phi2).
        const double det = J.block<2, 2>(1, 0).determinant();
        CHECK(det == Approx(arm.l1 * arm.l2 * std::sin(q[1])).epsilon(0).margin(1e-14));
        // link1 turns with phi1 only; phi2 acts after it.
        CHECK(jacobian(model, q, model.frame_index("link1")).col(1) == Vector6d::Zero());
    }
}

TEST_CASE("Jacobian columns are central differences of forward kinematics, world and body coordinates",
          "[jacobian]") {
    for (const auto& [name, model] : test_models()) {
        Random random;
        for (int trial = 0; trial < 50; ++trial) {
            const Eigen::VectorXd q = random_q(random, model.dof());
            for (const Target target : targets(model)) {
                INFO(name << ", " << describe(model, target) << ", q = " << q.transpose());
                CHECK_THAT(jacobian_of(model, q, target), IsNear(difference_jacobian(model, q, target, world_twist),
                                                                 difference_tolerance));
                CHECK_THAT(jacobian_of(model, q, target, true),
                           IsNear(difference_jacobian(model, q, target, body_twist), difference_tolerance));
            }
        }
    }
}

TEST_CASE("the body Jacobian is diag(R^T, R^T) J with R the frame's rotation", "[jacobian]") {
    for (const auto& [name, model] : test_models()) {
        Random random;
        for (int trial = 0; trial < 20; ++trial) {
            const Eigen::VectorXd q = random_q(random, model.dof());
            for (const Target target : targets(model)) {
                INFO(name << ", " << describe(model, target));
                const Eigen::Matrix3d R = placement(model, q, target).topLeftCorner<3, 3>();
                Eigen::Matrix<double, 6, 6> rotate_back = Eigen::Matrix<double, 6, 6>::Zero();
                rotate_back.topLeftCorner<3, 3>() = rotate_back.bottomRightCorner<3, 3>() = R.transpose();
                CHECK_THAT(jacobian_of(model, q, target, true), IsNear(rotate_back * jacobian_of(model, q, target)));
            }
        }
    }
}

TEST_CASE("joints that do not move a frame or point give exactly zero columns", "[jacobian]") {
    for (const auto& [name, model] : test_models()) {
        Random random;
        const Eigen::VectorXd q = random_q(random, model.dof());
        for (const Target target : targets(model)) {
            const int frame = target.point ? model.points[target.index].frame : target.index;
            const std::set<int> moving = joints_moving(model, frame);
            const Jacobian J = jacobian_of(model, q, target);
            for (int j = 0; j < model.dof(); ++j)
                if (moving.count(j) == 0) {
                    INFO(name << ", " << describe(model, target) << ", joint " << j);
                    CHECK(J.col(j) == Vector6d::Zero());
                }
        }
    }
}

TEST_CASE("a coupled joint's column is the sum of its motions' columns times their coefficients", "[jacobian]") {
    // CoupledArm with q1's two motions given separate joints: q1 (coefficient 1) and a new q3 standing
    // for the coefficient -2 motion, at the value the coupling gives it.
    const Model coupled = CoupledArm{}.model();
    Model split = coupled;
    split.joint_names.push_back("q1 in lower");
    split.frames[3].motions[1].amount = Affine{0.25, {{3, 1.0}}};
    Random random;
    for (int trial = 0; trial < 50; ++trial) {
        const Eigen::VectorXd q = random_q(random, 3);
        const Eigen::Vector4d q_split(q[0], q[1], q[2], -2.0 * q[1]);
        for (const Target target : targets(coupled)) {
            INFO(describe(coupled, target));
            const Jacobian J = jacobian_of(coupled, q, target), J_split = jacobian_of(split, q_split, target);
            CHECK_THAT(J.col(0), IsNear(J_split.col(0)));
            CHECK_THAT(J.col(2), IsNear(J_split.col(2)));
            CHECK_THAT(J.col(1), IsNear(J_split.col(1) - 2.0 * J_split.col(3)));
        }
    }
}

TEST_CASE("the hot paths into a reused Data allocate nothing and match the one-offs", "[jacobian]") {
    const Model model = SkewChain{}.model();
    Data data(model);
    Jacobian J(6, model.dof());
    // A block of a larger matrix binds to the Ref without a copy too.
    Eigen::MatrixXd stacked = Eigen::MatrixXd::Zero(12, model.dof());
    Random random;
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::VectorXd q = random_q(random, model.dof());
        for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
            std::size_t before = allocations();
            frame_jacobian(model, data, q, f, J);
            frame_body_jacobian(model, data, q, f, stacked.bottomRows(6));
            CHECK(allocations() == before);
            CHECK(J == jacobian(model, q, f));
            CHECK(Jacobian(stacked.bottomRows(6)) == body_jacobian(model, q, f));
            CHECK(data.poses[f] == pose(model, q, f));  // left at q
        }
        const std::size_t before = allocations();
        point_jacobian(model, data, q, 0, J);
        point_body_jacobian(model, data, q, 0, stacked.topRows(6));
        CHECK(allocations() == before);
        CHECK(J == point_jacobian(model, q, 0));
        CHECK(Jacobian(stacked.topRows(6)) == point_body_jacobian(model, q, 0));
    }
}

TEST_CASE("the one-off Jacobians reject what the hot paths only assert", "[jacobian]") {
    const Model model = TwoLinkArm{}.model();
    const Eigen::Vector2d q(0.1, 0.2);
    CHECK_THROWS_AS(jacobian(model, q, 4), std::invalid_argument);
    CHECK_THROWS_WITH(jacobian(model, q, 4), Contains("jacobian: frame index 4 is outside [0, 4)"));
    CHECK_THROWS_WITH(body_jacobian(model, q, -1), Contains("body_jacobian: frame index -1 is outside [0, 4)"));
    CHECK_THROWS_WITH(point_jacobian(model, q, 2), Contains("point_jacobian: point index 2 is outside [0, 2)"));
    CHECK_THROWS_WITH(point_body_jacobian(model, Eigen::Vector3d(0.1, 0.2, 0.3), 1),
                      Contains("point_body_jacobian: q has 3 entries, but the model has 2 joints"));
    Model broken = model;
    broken.frames[2].motions[1].amount.terms[0].first = 5;
    CHECK_THROWS_WITH(jacobian(broken, q, 3), Contains("motion 1: joint index 5 is outside [0, 2)"));
}
