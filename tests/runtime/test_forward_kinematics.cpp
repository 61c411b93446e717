// Tests of forward_kinematics.hpp against the lecture's closed forms (2.32, 2.33, Loesung 2.6),
// and that evaluation into a reused Data allocates nothing.
#include "kingen/rt/forward_kinematics.hpp"
#include "kingen/rt/homogeneous.hpp"
#include "kingen/rt/rotation.hpp"

#include "allocation_counter.hpp"
#include "test_models.hpp"
#include "test_support.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

using namespace kingen::rt;
using namespace kingen::rt::test;
using Catch::Matchers::Contains;

namespace {

Eigen::Vector3d position_of(const Eigen::Matrix4d& H) { return H.topRightCorner<3, 1>(); }
Eigen::Matrix3d rotation_of(const Eigen::Matrix4d& H) { return H.topLeftCorner<3, 3>(); }

}  // namespace

TEST_CASE("Aufgabe 2.4: the two-link arm's points match (2.32) and (2.33)", "[forward_kinematics]") {
    const TwoLinkArm arm;
    const auto [l1, l2, lc1, lc2] = arm;
    const Model model = arm.model();
    Data data(model);
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Vector2d q(random.angle(), random.angle());
        forward_kinematics(model, data, q);
        const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
        const double c12 = std::cos(q[0] + q[1]), s12 = std::sin(q[0] + q[1]);
        CHECK(data.poses[0] == Eigen::Matrix4d::Identity());
        const Eigen::Vector3d p_c1(0, lc1 * c1, lc1 * s1), p_e1(0, l1 * c1, l1 * s1);
        const Eigen::Vector3d p_c2(0, l1 * c1 + lc2 * c12, l1 * s1 + lc2 * s12);
        const Eigen::Vector3d p_e2(0, l1 * c1 + l2 * c12, l1 * s1 + l2 * s12);
        CHECK_THAT(data.positions[0], IsNear(p_c1));
        CHECK_THAT(position_of(data.poses[2]), IsNear(p_e1));
        CHECK_THAT(data.positions[1], IsNear(p_c2));
        CHECK_THAT(position_of(data.poses[3]), IsNear(p_e2));
        CHECK_THAT(rotation_of(data.poses[3]), IsNear(rotation_x(q[0] + q[1])));
    }
}

TEST_CASE("Aufgabe 2.6: the tower crane's trolley and load match Loesung 2.6", "[forward_kinematics]") {
    const TowerCrane crane;
    const Model model = crane.model();
    Data data(model);
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const double phi1 = random.angle(), l1 = random.uniform(0, 20), phi2 = random.angle(),
                     phi3 = random.angle(), l2 = random.uniform(0, 10);
        forward_kinematics(model, data, (Eigen::VectorXd(5) << phi1, l1, phi2, phi3, l2).finished());
        const double c1 = std::cos(phi1), s1 = std::sin(phi1), c2 = std::cos(phi2), s2 = std::sin(phi2),
                     c3 = std::cos(phi3), s3 = std::sin(phi3);
        const Eigen::Matrix3d R12 =
            (Eigen::Matrix3d() << c3, -s3, 0, s2 * s3, c3 * s2, c2, -c2 * s3, -c2 * c3, s2).finished();
        // Offsets up to 20 long: a few ulps of 20.
        CHECK_THAT(position_of(data.poses[2]), IsNear(Eigen::Vector3d(-l1 * s1, c1 * l1, crane.h), 1e-13));
        CHECK_THAT(position_of(data.poses[4]), IsNear(Eigen::Vector3d(-s1 * (l1 + c3 * l2 * s2) - c1 * l2 * s3,
                                                                      c1 * (l1 + c3 * l2 * s2) - l2 * s1 * s3,
                                                                      crane.h - c2 * c3 * l2), 1e-13));
        CHECK_THAT(rotation_of(data.poses[4]), IsNear(rotation_z(phi1) * R12));
    }
}

TEST_CASE("a rotation about a general axis by an affine angle", "[forward_kinematics]") {
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Vector3d axis = random.unit_vector(), point = random.vector();
        const double offset = random.angle(), gain = random.uniform(-2, 2);
        Model model;
        model.joint_names = {"q"};
        model.frames = {{"world", -1, {}}, {"body", 0, {rotation(axis, Affine{offset, {{0, gain}}})}}};
        model.points = {{"p", 1, point}};
        const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, random.angle());
        const Eigen::Matrix3d expected = Eigen::AngleAxisd(offset + gain * q[0], axis).toRotationMatrix();
        CHECK_THAT(pose(model, q, 1), IsNear(homogeneous(expected, Eigen::Vector3d::Zero())));
        CHECK_THAT(position(model, q, 0), IsNear(expected * point, 1e-13));
    }
}

TEST_CASE("a translation whose amount is affine in two joints moves along the rotated axis", "[forward_kinematics]") {
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Vector3d axis = random.unit_vector();
        Model model;
        model.joint_names = {"turn", "slide"};
        // Rz(turn), then along axis (in the turned frame) by 0.3 + 2 turn - 0.5 slide.
        model.frames = {{"world", -1, {}},
                        {"slider", 0, {rotation(Eigen::Vector3d::UnitZ(), joint(0)),
                                       translation(axis, Affine{0.3, {{0, 2.0}, {1, -0.5}}})}}};
        const Eigen::Vector2d q(random.angle(), random.uniform(-5, 5));
        const double distance = 0.3 + 2.0 * q[0] - 0.5 * q[1];
        const Eigen::Matrix4d H = pose(model, q, 1);
        CHECK_THAT(position_of(H), IsNear(rotation_z(q[0]) * axis * distance));
        CHECK_THAT(rotation_of(H), IsNear(rotation_z(q[0])));
    }
}

TEST_CASE("forward_kinematics into a reused Data allocates nothing and matches a fresh evaluation",
          "[forward_kinematics]") {
    const Model model = TowerCrane{}.model();
    Data data(model);
    Random random;
    Eigen::VectorXd q(model.dof());

    SECTION("the counter sees both allocation paths") {
        // Data's vectors come from operator new in the runtime; a strided q is copied by Eigen::Ref.
        std::size_t before = allocations();
        const Data other(model);
        CHECK(allocations() > before);
        const Eigen::VectorXd doubled = Eigen::VectorXd::Zero(2 * model.dof());
        const Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<2>> strided(doubled.data(), model.dof());
        before = allocations();
        forward_kinematics(model, data, strided);
        CHECK(allocations() > before);
    }
    SECTION("evaluation") {
        for (int trial = 0; trial < 100; ++trial) {
            for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = random.angle();
            const std::size_t before = allocations();
            forward_kinematics(model, data, q);
            const std::size_t allocated = allocations() - before;
            CHECK(allocated == 0);
            for (int f = 0; f < static_cast<int>(model.frames.size()); ++f)
                CHECK(data.poses[f] == pose(model, q, f));
        }
    }
}

TEST_CASE("the checked entry points reject what the hot path only asserts", "[forward_kinematics]") {
    const Model model = TwoLinkArm{}.model();
    Data data(model);
    const Eigen::Vector2d q(0.1, 0.2);
    CHECK_NOTHROW(forward_kinematics_checked(model, data, q));
    CHECK_THROWS_AS(forward_kinematics_checked(model, data, Eigen::Vector3d(0.1, 0.2, 0.3)), std::invalid_argument);
    CHECK_THROWS_WITH(forward_kinematics_checked(model, data, Eigen::Vector3d(0.1, 0.2, 0.3)),
                      Contains("q has 3 entries, but the model has 2 joints"));
    Data other(TowerCrane{}.model());
    CHECK_THROWS_WITH(forward_kinematics_checked(model, other, q),
                      Contains("data has 5 poses and 0 positions, but the model has 4 frames and 2 points"));
    Model broken = model;
    broken.points[0].frame = 7;
    CHECK_THROWS_WITH(forward_kinematics_checked(broken, data, q), Contains("point 'c1' lies in frame 7"));
    CHECK_THROWS_WITH(pose(model, q, 4), Contains("pose: frame index 4 is outside [0, 4)"));
    CHECK_THROWS_WITH(position(model, q, -1), Contains("position: point index -1 is outside [0, 2)"));
    forward_kinematics(model, data, q);
    CHECK(pose(model, q, 3) == data.poses[3]);
    CHECK(position(model, q, 1) == data.positions[1]);
}
