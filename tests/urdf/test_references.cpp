// The two URDF references (MuJoCo and a KDL tree) agree on every link of every vendored robot, and equal a few
// values worked out by hand, so that they cannot agree with each other wrongly.
#include "urdf_references.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

namespace ut = kingen::urdf_tests;

namespace {

constexpr int configurations = 1000;
constexpr double tolerance = 1e-12;

ut::Robot robot(const std::string& file) { return ut::load_robot(KINGEN_TEST_DATA_DIR "/robots/" + file); }

}  // namespace

TEST_CASE("urdf references: MuJoCo and KDL agree on every link's pose and Jacobian", "[urdf][references]") {
    const std::string file = GENERATE(as<std::string>{}, "panda.urdf", "ur5.urdf", "ur10.urdf", "double_pendulum.urdf",
                                      "kuka_iiwa.urdf", "xarm6_with_gripper.urdf", "nao.urdf", "vision60.urdf");
    INFO(file);
    const ut::Robot r = robot(file);
    const ut::MujocoReference mujoco(r);
    const ut::KdlReference kdl(r);
    std::mt19937_64 rng(20240612);
    double worst_pose = 0, worst_jacobian = 0, largest_jacobian = 0;
    for (int n = 0; n < configurations; ++n) {
        const Eigen::VectorXd q = ut::random_configuration(r, rng);
        const ut::LinkStates m = mujoco.states(q);
        const ut::LinkStates k = kdl.states(q);
        REQUIRE(m.size() == r.links.size());
        REQUIRE(k.size() == r.links.size());
        for (const std::string& link : r.links) {
            const ut::LinkState& a = m.at(link);
            const ut::LinkState& b = k.at(link);
            worst_pose = std::max(worst_pose, (a.pose - b.pose).cwiseAbs().maxCoeff());
            worst_jacobian = std::max(worst_jacobian, (a.jacobian - b.jacobian).cwiseAbs().maxCoeff());
            largest_jacobian = std::max(largest_jacobian, a.jacobian.cwiseAbs().maxCoeff());
        }
    }
    WARN(file << ": " << r.links.size() << " links, " << r.joints.size() << " joints (" << r.dof()
              << " independent); worst |MuJoCo - KDL|: pose " << worst_pose << ", Jacobian " << worst_jacobian);
    CHECK(worst_pose <= tolerance);
    CHECK(worst_jacobian <= tolerance);
    CHECK(largest_jacobian > 0.1);  // the Jacobians compared are not all zero
}

TEST_CASE("urdf references: the double pendulum's tip at q = (pi/6, pi/3), by hand", "[urdf][references]") {
    // joint1 at x = 0.025 about x, joint2 at (0.0125, 0, 0.1) about x, link3 at (0, 0, 0.2) from link2: the tip is
    // (0.0375, -0.1 sin q1 - 0.2 sin(q1 + q2), 0.1 cos q1 + 0.2 cos(q1 + q2)), turned by Rx(q1 + q2) = Rx(pi/2).
    const ut::Robot r = robot("double_pendulum.urdf");
    const Eigen::Vector2d q(M_PI / 6, M_PI / 3);
    Eigen::Matrix4d pose;
    pose << 1, 0, 0, 0.0375,  //
        0, 0, -1, -0.25,      //
        0, 1, 0, 0.1 * std::cos(M_PI / 6), 0, 0, 0, 1;
    // Columns: axis x cross (tip - joint origin); joint1 at (0.025, 0, 0), joint2 at (0.0375, -0.05, 0.1 cos(pi/6)).
    Eigen::MatrixXd jacobian(6, 2);
    jacobian << 0, 0,                   //
        -0.1 * std::cos(M_PI / 6), 0,  //
        -0.25, -0.2,                   //
        1, 1, 0, 0, 0, 0;
    for (const ut::LinkStates& states : {ut::MujocoReference(r).states(q), ut::KdlReference(r).states(q)}) {
        CHECK((states.at("link3").pose - pose).cwiseAbs().maxCoeff() < 1e-14);
        CHECK((states.at("link3").jacobian - jacobian).cwiseAbs().maxCoeff() < 1e-14);
    }
}

TEST_CASE("urdf references: the UR5's tool0 at q = 0, by hand", "[urdf][references]") {
    // Along the arm at q = 0: x = 0.425 + 0.39225, y = 0.13585 - 0.1197 + 0.093 + 0.0823, z = 0.089159 - 0.09465;
    // tool0 is turned by Ry(pi) Rx(-pi/2). The file writes pi/2 as 1.57079632679 (4.9e-12 short).
    const ut::Robot r = robot("ur5.urdf");
    Eigen::Matrix4d pose;
    pose << -1, 0, 0, 0.81725,  //
        0, 0, 1, 0.19145,       //
        0, 1, 0, -0.005491, 0, 0, 0, 1;
    for (const ut::LinkStates& states : {ut::MujocoReference(r).states(Eigen::VectorXd::Zero(6)),
                                         ut::KdlReference(r).states(Eigen::VectorXd::Zero(6))}) {
        CHECK((states.at("tool0").pose - pose).cwiseAbs().maxCoeff() < 1e-10);
    }
}

TEST_CASE("urdf references: the xArm gripper's mimic joints keep its fingers parallel to the hand",
          "[urdf][references]") {
    // left_outer_knuckle turns about +x by drive_joint, left_finger (mimic, multiplier 1) about -x by the same angle:
    // the finger keeps the hand's orientation and drive_joint adds no angular velocity to it. Without the mimic
    // joints set, the finger would turn with the knuckle.
    const ut::Robot r = robot("xarm6_with_gripper.urdf");
    REQUIRE(r.dof() == 7);
    REQUIRE(r.joints.size() == 12);
    const int drive = r.column(r.index.at("drive_joint")).first;
    std::mt19937_64 rng(7);
    const ut::MujocoReference mujoco(r);
    const ut::KdlReference kdl(r);
    for (int n = 0; n < 10; ++n) {
        Eigen::VectorXd q = ut::random_configuration(r, rng);
        q[drive] = 0.3 + 0.05 * n;
        for (const ut::LinkStates& states : {mujoco.states(q), kdl.states(q)}) {
            for (const char* finger : {"left_finger", "right_finger"}) {
                INFO(finger);
                const Eigen::Matrix3d relative = states.at("xarm_gripper_base_link").pose.topLeftCorner<3, 3>().transpose() *
                                                 states.at(finger).pose.topLeftCorner<3, 3>();
                CHECK((relative - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-14);
                CHECK(states.at(finger).jacobian.block<3, 1>(3, drive).norm() < 1e-14);
                CHECK(states.at(finger).jacobian.block<3, 1>(0, drive).norm() > 0.01);  // it moves, though
            }
        }
    }
}

TEST_CASE("urdf references: the NAO's oblique hip axes, the right one a mimic of the left", "[urdf][references]") {
    // LHipYawPitch turns the pelvis about (0, 0.707106, -0.707106) (not of unit length in the file, taken as its
    // direction) at (0, 0.05, -0.085) from the torso (= base_link, the root); RHipYawPitch mimics it (multiplier 1)
    // about (0, 0.707106, 0.707106) at (0, -0.05, -0.085).
    const ut::Robot r = robot("nao.urdf");
    const int hip = r.column(r.index.at("LHipYawPitch")).first;
    REQUIRE(r.column(r.index.at("RHipYawPitch")) == std::pair<int, double>(hip, 1.0));
    std::mt19937_64 rng(11);
    Eigen::VectorXd q = ut::random_configuration(r, rng);
    q[hip] = 0.5;
    const double h = std::sqrt(0.5);
    const Eigen::Vector3d left_axis(0, h, -h), right_axis(0, h, h);
    Eigen::Matrix4d left = Eigen::Matrix4d::Identity(), right = Eigen::Matrix4d::Identity();
    left.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.5, left_axis).toRotationMatrix();
    left.topRightCorner<3, 1>() = Eigen::Vector3d(0, 0.05, -0.085);
    right.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.5, right_axis).toRotationMatrix();
    right.topRightCorner<3, 1>() = Eigen::Vector3d(0, -0.05, -0.085);
    for (const ut::LinkStates& states : {ut::MujocoReference(r).states(q), ut::KdlReference(r).states(q)}) {
        CHECK((states.at("LPelvis").pose - left).cwiseAbs().maxCoeff() < 1e-14);
        CHECK((states.at("RPelvis").pose - right).cwiseAbs().maxCoeff() < 1e-14);
        CHECK((states.at("LPelvis").jacobian.block<3, 1>(3, hip) - left_axis).norm() < 1e-14);
        CHECK((states.at("RPelvis").jacobian.block<3, 1>(3, hip) - right_axis).norm() < 1e-14);
        CHECK(states.at("LPelvis").jacobian.block<3, 1>(0, hip).norm() < 1e-14);  // the axis runs through its origin
    }
}
