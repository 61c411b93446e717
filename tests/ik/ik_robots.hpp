// The chains whose closed-form IK kernels tests/ik/test_ik_closed_form.cpp checks and bench/bench_ik.cpp times: one
// traits struct each (members: ik_traits.hpp) over the header kingen_add_kinematics generates at build time from its
// spec (tests/ik/CMakeLists.txt, bench/CMakeLists.txt), listed in Robots.
//
// `calls` are the sqrt, atan2 and sincos counts of the `// ops:` line above the kernel ik_<frame> in its header. The
// families' constants are the specs' DH numbers (tests/ik/specs/, specs/). No chain here has a joint off the path to
// its target frame.
#pragma once

#include "ik_traits.hpp"

#include "euler_zyz.hpp"
#include "iiwa14.hpp"
#include "irb120.hpp"
#include "kr6_r900_sixx.hpp"
#include "panda.hpp"
#include "puma560.hpp"
#include "rpy.hpp"
#include "scara.hpp"
#include "stanford_arm.hpp"
#include "tower_crane.hpp"
#include "two_link_arm.hpp"
#include "two_link_arm_limited.hpp"
#include "ur10.hpp"
#include "ur5.hpp"

#include "kingen/rt/ik.hpp"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <tuple>
#include <vector>

namespace kingen::ik_test {

// What the traits of a chain with Dof joints and the kernel's IkFlags share; a redundant arm's traits redeclare
// free_joints, a chain whose kernel reads part of H redeclares target.
template <int Dof, class IkFlags>
struct Chain {
    static constexpr int dof = Dof;
    static constexpr std::array<int, 0> free_joints = {};
    static constexpr Target target = Target::pose;
    using Flags = IkFlags;
    using Q = Eigen::Matrix<double, Dof, 1>;
    using NoFree = Eigen::Matrix<double, 0, 1>;
};

constexpr std::array<Joint, 6> six_revolute = {Joint::revolute, Joint::revolute, Joint::revolute,
                                               Joint::revolute, Joint::revolute, Joint::revolute};
constexpr std::array<Joint, 7> seven_revolute = {Joint::revolute, Joint::revolute, Joint::revolute, Joint::revolute,
                                                 Joint::revolute, Joint::revolute, Joint::revolute};

// The first of the angles that lies within [lower, upper] wrapped into [-pi, pi]; NaN (which no limits hold, so
// check_family fails on it) when none does.
inline double first_within(std::initializer_list<double> angles, double lower, double upper) {
    for (double a : angles) {
        const double wrapped = std::remainder(a, 2 * pi);
        if (lower <= wrapped && wrapped <= upper) return wrapped;
    }
    return std::numeric_limits<double>::quiet_NaN();
}

// The angle of the wrist centre seen from the shoulder axis, in the plane of the upper arm, for a spherical-wrist arm
// whose upper arm is a (along x of the DH frame after the shoulder joint) and whose forearm, in the frame after the
// elbow joint, reaches (x, y) = (a3, d4) at elbow angle theta3.
inline double wrist_angle(double a2, double a3, double d4, double theta3) {
    const double c = std::cos(theta3), s = std::sin(theta3);
    return std::atan2(a3 * s + d4 * c, a2 + a3 * c - d4 * s);
}

// --- The lecture's planar chains (specs/) ---

// specs/two_link_arm.yaml: l1 = 1, l2 = 0.8, unlimited joints; the kernel reads the tip's position.
struct TwoLinkArm : Chain<two_link_arm::dof, two_link_arm::IkFlags> {
    static constexpr const char* name = "two_link_arm";
    static constexpr int branches = two_link_arm::ik_tip_branches;
    static constexpr int max_solutions = two_link_arm::ik_tip_max_solutions;
    static constexpr std::array<Joint, dof> joints = {Joint::revolute, Joint::revolute};
    static constexpr Target target = Target::position;
    static constexpr Calls calls = {3, 3, 0};
    static Eigen::Matrix4d pose(const Q& q) { return two_link_arm::pose_tip(q); }
    template <std::size_t N>
    static int ik(const Eigen::Matrix4d& H, const NoFree&, std::array<Q, N>& q, std::array<Flags, N>& flags) {
        return two_link_arm::ik_tip(H, q, flags);
    }
    static void pose_and_jacobian(const Q& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, dof>& J) {
        two_link_arm::pose_and_jacobian_tip(q, H, J);
    }
    static rt::JointLimits<dof> limits() {
        return rt::joint_limits(two_link_arm::lower_limits, two_link_arm::upper_limits);
    }
    static std::vector<Family<dof>> near_singular() {
        return {{"stretched elbow, phi2 = 1e-9", [](Q& q) { q[1] = 1e-9; }},
                {"stretched elbow, phi2 = -1e-9", [](Q& q) { q[1] = -1e-9; }},
                {"stretched elbow, phi2 = 0", [](Q& q) { q[1] = 0; }},  // the branches meet, no angle is free
                {"folded elbow, phi2 = pi - 1e-9", [](Q& q) { q[1] = pi - 1e-9; }},
                {"folded elbow, phi2 = pi", [](Q& q) { q[1] = pi; }}};
    }
    static std::vector<Family<dof>> singular() { return {}; }  // l1 != l2: the position always fixes both angles
    static std::vector<PartlyFlagged<dof>> partly_flagged() { return {}; }
};

// tests/ik/specs/two_link_arm_limited.yaml: l1 = l2 = 0.9, so that the target can be on the shoulder axis (phi1 free),
// and limits that hold two 2*pi variants of phi1 and drop the wrapped phi2 in (-pi, -2.5).
struct TwoLinkArmLimited : Chain<two_link_arm_limited::dof, two_link_arm_limited::IkFlags> {
    static constexpr const char* name = "two_link_arm_limited";
    static constexpr int branches = two_link_arm_limited::ik_tip_branches;
    static constexpr int max_solutions = two_link_arm_limited::ik_tip_max_solutions;
    static constexpr std::array<Joint, dof> joints = {Joint::revolute, Joint::revolute};
    static constexpr Target target = Target::position;
    static constexpr Calls calls = {3, 3, 0};
    static Eigen::Matrix4d pose(const Q& q) { return two_link_arm_limited::pose_tip(q); }
    template <std::size_t N>
    static int ik(const Eigen::Matrix4d& H, const NoFree&, std::array<Q, N>& q, std::array<Flags, N>& flags) {
        return two_link_arm_limited::ik_tip(H, q, flags);
    }
    static void pose_and_jacobian(const Q& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, dof>& J) {
        two_link_arm_limited::pose_and_jacobian_tip(q, H, J);
    }
    static rt::JointLimits<dof> limits() {
        return rt::joint_limits(two_link_arm_limited::lower_limits, two_link_arm_limited::upper_limits);
    }
    // Within about 1e-8 of the shoulder axis (phi2 from pi - 1e-8 to pi - 1e-11) cos(phi2) rounds to -1, so the
    // kernel's phi2 is pi, l1 + l2 cos(phi2) = 0 and phi1's equations have right-hand sides 0: the kernel takes phi1
    // as free there (flagged, 0 by convention), which reproduces the tip to the tip's distance from the axis.
    static std::vector<Family<dof>> near_singular() {
        return {{"stretched elbow, phi2 = 1e-9", [](Q& q) { q[1] = 1e-9; }},
                {"near the shoulder axis, phi2 = pi - 1e-7", [](Q& q) { q[1] = pi - 1e-7; }},
                {"near the shoulder axis, phi2 = pi - 1e-9 (the tip 9e-10 from it)", [](Q& q) { q[1] = pi - 1e-9; }},
                {"nearer the shoulder axis, phi2 = pi - 1e-12", [](Q& q) { q[1] = pi - 1e-12; }}};
    }
    static std::vector<Family<dof>> singular() {
        return {{"on the shoulder axis, phi2 = pi", [](Q& q) { q[1] = pi; }}};
    }
    static std::vector<PartlyFlagged<dof>> partly_flagged() { return {}; }
};

// --- The lecture's orientation chains (specs/): three axes through the origin, the frame's position always 0 ---

constexpr std::array<Joint, 3> three_revolute = {Joint::revolute, Joint::revolute, Joint::revolute};

// specs/euler_zyz.yaml: R = Rz(phi) Ry(theta) Rz(psi), unlimited. At theta = 0 and pi, phi and psi turn about one
// axis and the pose fixes only their sum or difference (the convention splits it).
struct EulerZyz : Chain<euler_zyz::dof, euler_zyz::IkFlags> {
    static constexpr const char* name = "euler_zyz";
    static constexpr int branches = euler_zyz::ik_body_branches;
    static constexpr int max_solutions = euler_zyz::ik_body_max_solutions;
    static constexpr std::array<Joint, dof> joints = three_revolute;
    static constexpr Calls calls = {5, 3, 0};
    static Eigen::Matrix4d pose(const Q& q) { return euler_zyz::pose_body(q); }
    template <std::size_t N>
    static int ik(const Eigen::Matrix4d& H, const NoFree&, std::array<Q, N>& q, std::array<Flags, N>& flags) {
        return euler_zyz::ik_body(H, q, flags);
    }
    static void pose_and_jacobian(const Q& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, dof>& J) {
        euler_zyz::pose_and_jacobian_body(q, H, J);
    }
    static rt::JointLimits<dof> limits() { return rt::joint_limits(euler_zyz::lower_limits, euler_zyz::upper_limits); }
    static std::vector<Family<dof>> near_singular() {
        return {{"theta = 1e-9", [](Q& q) { q[1] = 1e-9; }}, {"theta = pi - 1e-9", [](Q& q) { q[1] = pi - 1e-9; }}};
    }
    static std::vector<Family<dof>> singular() {
        return {{"theta = 0", [](Q& q) { q[1] = 0; }}, {"theta = pi", [](Q& q) { q[1] = pi; }}};
    }
    static std::vector<PartlyFlagged<dof>> partly_flagged() { return {}; }
};

// specs/rpy.yaml: R = Rz(phi) Ry(theta) Rx(psi), unlimited. At theta = +-pi/2 (gimbal lock) the axes of phi and psi
// coincide.
struct Rpy : Chain<rpy::dof, rpy::IkFlags> {
    static constexpr const char* name = "rpy";
    static constexpr int branches = rpy::ik_body_branches;
    static constexpr int max_solutions = rpy::ik_body_max_solutions;
    static constexpr std::array<Joint, dof> joints = three_revolute;
    static constexpr Calls calls = {8, 5, 0};
    static Eigen::Matrix4d pose(const Q& q) { return rpy::pose_body(q); }
    template <std::size_t N>
    static int ik(const Eigen::Matrix4d& H, const NoFree&, std::array<Q, N>& q, std::array<Flags, N>& flags) {
        return rpy::ik_body(H, q, flags);
    }
    static void pose_and_jacobian(const Q& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, dof>& J) {
        rpy::pose_and_jacobian_body(q, H, J);
    }
    static rt::JointLimits<dof> limits() { return rt::joint_limits(rpy::lower_limits, rpy::upper_limits); }
    static std::vector<Family<dof>> near_singular() {
        return {{"theta = pi/2 - 1e-9", [](Q& q) { q[1] = pi / 2 - 1e-9; }},
                {"theta = -pi/2 + 1e-9", [](Q& q) { q[1] = -pi / 2 + 1e-9; }}};
    }
    static std::vector<Family<dof>> singular() {
        return {{"theta = pi/2", [](Q& q) { q[1] = pi / 2; }}, {"theta = -pi/2", [](Q& q) { q[1] = -pi / 2; }}};
    }
    static std::vector<PartlyFlagged<dof>> partly_flagged() { return {}; }
};

// specs/scara.yaml (RRPR): the kernel reads the tool's position and its x axis. a1 != a2 and theta2 within +-2.5:
// never on the shoulder axis.
struct Scara : Chain<scara::dof, scara::IkFlags> {
    static constexpr const char* name = "scara";
    static constexpr int branches = scara::ik_tool_branches;
    static constexpr int max_solutions = scara::ik_tool_max_solutions;
    static constexpr std::array<Joint, dof> joints = {Joint::revolute, Joint::revolute, Joint::prismatic,
                                                      Joint::revolute};
    static constexpr Calls calls = {5, 5, 0};
    static Eigen::Matrix4d pose(const Q& q) { return scara::pose_tool(q); }
    template <std::size_t N>
    static int ik(const Eigen::Matrix4d& H, const NoFree&, std::array<Q, N>& q, std::array<Flags, N>& flags) {
        return scara::ik_tool(H, q, flags);
    }
    static void pose_and_jacobian(const Q& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, dof>& J) {
        scara::pose_and_jacobian_tool(q, H, J);
    }
    static rt::JointLimits<dof> limits() { return rt::joint_limits(scara::lower_limits, scara::upper_limits); }
    static std::vector<Family<dof>> near_singular() {
        return {{"stretched elbow, theta2 = 1e-9", [](Q& q) { q[1] = 1e-9; }},
                {"stretched elbow, theta2 = 0", [](Q& q) { q[1] = 0; }}};
    }
    static std::vector<Family<dof>> singular() { return {}; }
    static std::vector<PartlyFlagged<dof>> partly_flagged() { return {}; }
};

// specs/tower_crane.yaml (R P R R P): the kernel reads the whole pose. The rope l2 is unlimited in the spec; the draws
// need a range, so here it is paid out from 0 to the tower's height h = 12 (away from the singular family below, the
// kernel's l2 is unique, so this range cannot drop a solution).
struct TowerCrane : Chain<tower_crane::dof, tower_crane::IkFlags> {
    static constexpr const char* name = "tower_crane";
    static constexpr int branches = tower_crane::ik_load_branches;
    static constexpr int max_solutions = tower_crane::ik_load_max_solutions;
    static constexpr std::array<Joint, dof> joints = {Joint::revolute, Joint::prismatic, Joint::revolute,
                                                      Joint::revolute, Joint::prismatic};
    static constexpr Calls calls = {8, 5, 0};
    static Eigen::Matrix4d pose(const Q& q) { return tower_crane::pose_load(q); }
    template <std::size_t N>
    static int ik(const Eigen::Matrix4d& H, const NoFree&, std::array<Q, N>& q, std::array<Flags, N>& flags) {
        return tower_crane::ik_load(H, q, flags);
    }
    static void pose_and_jacobian(const Q& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, dof>& J) {
        tower_crane::pose_and_jacobian_load(q, H, J);
    }
    static rt::JointLimits<dof> limits() {
        std::array<double, dof> lower = tower_crane::lower_limits, upper = tower_crane::upper_limits;
        lower[4] = 0;
        upper[4] = tower_crane::Params{}.h;
        return rt::joint_limits(lower, upper);
    }
    static std::vector<Family<dof>> near_singular() {
        return {{"trolley at the tower, l1 = 0", [](Q& q) { q[1] = 0; }},
                {"rope horizontal, phi2 = pi/2 - 1e-9", [](Q& q) { q[2] = pi / 2 - 1e-9; }}};
    }
    // With the rope horizontal phi1 and phi3 turn about parallel axes: the pose leaves a self-motion (phi1 with l1 and
    // l2), and the kernel splits phi1 + phi3 evenly between them (both unlimited), the rest from the pose. Its l2 there
    // can lie anywhere (the spec leaves it unlimited), not only in the draws' range, so the family is the
    // configurations the convention gives back.
    static std::vector<Family<dof>> singular() {
        return {{"rope horizontal, phi2 = pi/2, phi1 = phi3 (the convention's)", [](Q& q) {
                     q[0] = q[3] = std::remainder(q[0] + q[3], 2 * pi) / 2;
                     q[2] = pi / 2;
                 }}};
    }
    static std::vector<PartlyFlagged<dof>> partly_flagged() { return {}; }
};

// --- 6R arms with three parallel axes ---

// specs/ur5.yaml: q2, q3, q4 parallel, 8 branches.
struct Ur5 : Chain<ur5::dof, ur5::IkFlags> {
    static constexpr const char* name = "ur5";
    static constexpr int branches = ur5::ik_tool0_branches;
    static constexpr int max_solutions = ur5::ik_tool0_max_solutions;
    static constexpr std::array<Joint, dof> joints = six_revolute;
    static constexpr Calls calls = {23, 20, 0};
    static Eigen::Matrix4d pose(const Q& q) { return ur5::pose_tool0(q); }
    template <std::size_t N>
    static int ik(const Eigen::Matrix4d& H, const NoFree&, std::array<Q, N>& q, std::array<Flags, N>& flags) {
        return ur5::ik_tool0(H, q, flags);
    }
    static void pose_and_jacobian(const Q& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, dof>& J) {
        ur5::pose_and_jacobian_tool0(q, H, J);
    }
    static rt::JointLimits<dof> limits() { return rt::joint_limits(ur5::lower_limits, ur5::upper_limits); }
    static std::vector<Family<dof>> near_singular() {
        return {{"wrist, q5 = 1e-9", [](Q& q) { q[4] = 1e-9; }},
                {"wrist, q5 = -1e-9", [](Q& q) { q[4] = -1e-9; }},
                {"stretched elbow, q3 = 1e-9", [](Q& q) { q[2] = 1e-9; }},
                {"stretched elbow, q3 = 0", [](Q& q) { q[2] = 0; }}};
    }
    // At q5 = 0 exactly the UR5 has a self-motion (axes 2, 3, 4 and 6 parallel): the kernel takes q6 where the
    // planar q2, q3, q4 reach the wrist with the elbow at a right angle (or nearest to it), flagged.
    static std::vector<Family<dof>> singular() { return {{"wrist, q5 = 0", [](Q& q) { q[4] = 0; }}}; }
    static std::vector<PartlyFlagged<dof>> partly_flagged() { return {}; }
};

// tests/ik/specs/ur10.yaml: as the UR5, every joint within +-2*pi.
struct Ur10 : Chain<ur10::dof, ur10::IkFlags> {
    static constexpr const char* name = "ur10";
    static constexpr int branches = ur10::ik_tool0_branches;
    static constexpr int max_solutions = ur10::ik_tool0_max_solutions;
    static constexpr std::array<Joint, dof> joints = six_revolute;
    static constexpr Calls calls = {23, 20, 0};
    static Eigen::Matrix4d pose(const Q& q) { return ur10::pose_tool0(q); }
    template <std::size_t N>
    static int ik(const Eigen::Matrix4d& H, const NoFree&, std::array<Q, N>& q, std::array<Flags, N>& flags) {
        return ur10::ik_tool0(H, q, flags);
    }
    static void pose_and_jacobian(const Q& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, dof>& J) {
        ur10::pose_and_jacobian_tool0(q, H, J);
    }
    static rt::JointLimits<dof> limits() { return rt::joint_limits(ur10::lower_limits, ur10::upper_limits); }
    static std::vector<Family<dof>> near_singular() { return Ur5::near_singular(); }
    static std::vector<Family<dof>> singular() { return Ur5::singular(); }  // as on the UR5
    static std::vector<PartlyFlagged<dof>> partly_flagged() { return {}; }
};

// --- 6R arms with a spherical wrist (the Stanford arm's third joint prismatic) ---

// tests/ik/specs/puma560.yaml. Its shoulder offset d3 keeps the wrist centre off the base axis; with the wrist centre
// straight above (or below) the shoulder in the arm's plane the two q1 branches meet.
struct Puma560 : Chain<puma560::dof, puma560::IkFlags> {
    static constexpr const char* name = "puma560";
    static constexpr int branches = puma560::ik_tool0_branches;
    static constexpr int max_solutions = puma560::ik_tool0_max_solutions;
    static constexpr std::array<Joint, dof> joints = six_revolute;
    static constexpr Calls calls = {24, 20, 0};
    static constexpr double a2 = 0.4318, a3 = 0.0203, d4 = 0.4318;
    static Eigen::Matrix4d pose(const Q& q) { return puma560::pose_tool0(q); }
    template <std::size_t N>
    static int ik(const Eigen::Matrix4d& H, const NoFree&, std::array<Q, N>& q, std::array<Flags, N>& flags) {
        return puma560::ik_tool0(H, q, flags);
    }
    static void pose_and_jacobian(const Q& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, dof>& J) {
        puma560::pose_and_jacobian_tool0(q, H, J);
    }
    static rt::JointLimits<dof> limits() { return rt::joint_limits(puma560::lower_limits, puma560::upper_limits); }
    static std::vector<Family<dof>> near_singular() {
        return {{"wrist, q5 = 1e-9", [](Q& q) { q[4] = 1e-9; }},
                {"wrist, q5 = -1e-9", [](Q& q) { q[4] = -1e-9; }},
                {"stretched elbow, q3 = -atan2(d4, a3) + 1e-9", [](Q& q) { q[2] = -std::atan2(d4, a3) + 1e-9; }},
                {"stretched elbow, q3 = -atan2(d4, a3)", [](Q& q) { q[2] = -std::atan2(d4, a3); }},
                {"wrist centre above the shoulder, the q1 branches meet", [](Q& q) {
                     // The base axis is y of the frame after q1: the wrist centre's x there is 0.
                     const double phi = wrist_angle(a2, a3, d4, q[2]);
                     q[1] = first_within({pi / 2 - phi, -pi / 2 - phi}, puma560::lower_limits[1],
                                         puma560::upper_limits[1]);
                 }}};
    }
    // q5 = 0 with q3 near the folded elbow: the kernel's q5 comes out about 2e-12 there, within its singular test
    // (sin q5 within 100 times the working precision).
    static std::vector<Family<dof>> singular() { return {{"wrist, q5 = 0", [](Q& q) { q[4] = 0; }}}; }
    static std::vector<PartlyFlagged<dof>> partly_flagged() { return {}; }
};

// tests/ik/specs/kr6_r900_sixx.yaml. Its wrist centre can be on the base axis (q1 free): q2 turns it there, the
// shoulder axis being a1 = 0.025 off the base axis.
struct Kr6R900Sixx : Chain<kr6_r900_sixx::dof, kr6_r900_sixx::IkFlags> {
    static constexpr const char* name = "kr6_r900_sixx";
    static constexpr int branches = kr6_r900_sixx::ik_tool0_branches;
    static constexpr int max_solutions = kr6_r900_sixx::ik_tool0_max_solutions;
    static constexpr std::array<Joint, dof> joints = six_revolute;
    static constexpr Calls calls = {38, 27, 0};
    static constexpr double a1 = 0.025, a2 = 0.455, a3 = 0.035, d4 = 0.42;  // d4: the spec's -0.42 along a -z
    static Eigen::Matrix4d pose(const Q& q) { return kr6_r900_sixx::pose_tool0(q); }
    template <std::size_t N>
    static int ik(const Eigen::Matrix4d& H, const NoFree&, std::array<Q, N>& q, std::array<Flags, N>& flags) {
        return kr6_r900_sixx::ik_tool0(H, q, flags);
    }
    static void pose_and_jacobian(const Q& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, dof>& J) {
        kr6_r900_sixx::pose_and_jacobian_tool0(q, H, J);
    }
    static rt::JointLimits<dof> limits() {
        return rt::joint_limits(kr6_r900_sixx::lower_limits, kr6_r900_sixx::upper_limits);
    }
    static std::vector<Family<dof>> near_singular() {
        return {{"wrist, q5 = 1e-9", [](Q& q) { q[4] = 1e-9; }},
                {"wrist, q5 = -1e-9", [](Q& q) { q[4] = -1e-9; }},
                {"stretched elbow, q3 = atan2(a3, d4) + 1e-9", [](Q& q) { q[2] = std::atan2(a3, d4) + 1e-9; }},
                {"stretched elbow, q3 = atan2(a3, d4)", [](Q& q) { q[2] = std::atan2(a3, d4); }}};
    }
    // With the wrist centre on the base axis q1 is free: the kernel takes it where q5 is +-90 degrees (or nearest to
    // it), the middle of its range.
    static std::vector<Family<dof>> singular() {
        return {{"wrist, q5 = 0", [](Q& q) { q[4] = 0; }},
                {"wrist centre on the base axis (q1 free)", [](Q& q) {
                     // In the frame after q1 the base axis is the line x = -a1 along y (up is -y), and the wrist
                     // centre is at distance r from the shoulder axis, at the angle phi + q2.
                     const double theta3 = q[2] - pi / 2, phi = wrist_angle(a2, a3, d4, theta3);
                     const double r = std::hypot(a2 + a3 * std::cos(theta3) - d4 * std::sin(theta3),
                                                 a3 * std::sin(theta3) + d4 * std::cos(theta3));
                     const double turn = std::acos(-a1 / r);
                     q[1] = first_within({-turn - phi, turn - phi}, kr6_r900_sixx::lower_limits[1],
                                         kr6_r900_sixx::upper_limits[1]);
                 }}};
    }
    static std::vector<PartlyFlagged<dof>> partly_flagged() { return {}; }
};

// tests/ik/specs/irb120.yaml. Its shoulder axis meets the base axis: q2 can turn the wrist centre onto it (q1 free).
struct Irb120 : Chain<irb120::dof, irb120::IkFlags> {
    static constexpr const char* name = "irb120";
    static constexpr int branches = irb120::ik_tool0_branches;
    static constexpr int max_solutions = irb120::ik_tool0_max_solutions;
    static constexpr std::array<Joint, dof> joints = six_revolute;
    static constexpr Calls calls = {38, 27, 0};
    static constexpr double a2 = 0.27, a3 = 0.07, d4 = 0.302;
    static Eigen::Matrix4d pose(const Q& q) { return irb120::pose_tool0(q); }
    template <std::size_t N>
    static int ik(const Eigen::Matrix4d& H, const NoFree&, std::array<Q, N>& q, std::array<Flags, N>& flags) {
        return irb120::ik_tool0(H, q, flags);
    }
    static void pose_and_jacobian(const Q& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, dof>& J) {
        irb120::pose_and_jacobian_tool0(q, H, J);
    }
    static rt::JointLimits<dof> limits() { return rt::joint_limits(irb120::lower_limits, irb120::upper_limits); }
    static std::vector<Family<dof>> near_singular() {
        return {{"wrist, q5 = 1e-9", [](Q& q) { q[4] = 1e-9; }},
                {"wrist, q5 = -1e-9", [](Q& q) { q[4] = -1e-9; }},
                {"stretched elbow, q3 = -atan2(d4, a3) + 1e-9", [](Q& q) { q[2] = -std::atan2(d4, a3) + 1e-9; }},
                {"stretched elbow, q3 = -atan2(d4, a3)", [](Q& q) { q[2] = -std::atan2(d4, a3); }}};
    }
    static std::vector<Family<dof>> singular() { return {{"wrist, q5 = 0", [](Q& q) { q[4] = 0; }}}; }
    // With the wrist centre on the base axis q1 is free: the kernel takes it where q5 is +-90 degrees, the middle of
    // its range, or, where no q1 gives that, nearest to it and 0. Where the wrist needs q5 near its limit (+-120
    // degrees) and q1 near its own (+-165), both can miss: 996 of 1000 configurations got a flagged solution (at the
    // other 4 the nearest q1 lies beyond +-165 degrees and q1 = 0 puts q5 beyond +-120).
    static std::vector<PartlyFlagged<dof>> partly_flagged() {
        return {{{"wrist centre on the base axis (q1 free)", [](Q& q) {
                     // In the frame after q1 the base axis is y (up is -y); the DH angle of q2 is q2 - pi/2.
                     const double phi = wrist_angle(a2, a3, d4, q[2]);
                     q[1] = first_within({-phi, pi - phi}, irb120::lower_limits[1], irb120::upper_limits[1]);
                 }},
                 0.49}};
    }
};

// tests/ik/specs/stanford_arm.yaml (RRPRRR). Its shoulder offset d2 keeps the wrist centre off the base axis; with
// the prismatic joint straight up (q2 = 0) the two q1 branches meet.
struct StanfordArm : Chain<stanford_arm::dof, stanford_arm::IkFlags> {
    static constexpr const char* name = "stanford_arm";
    static constexpr int branches = stanford_arm::ik_tool0_branches;
    static constexpr int max_solutions = stanford_arm::ik_tool0_max_solutions;
    static constexpr std::array<Joint, dof> joints = {Joint::revolute, Joint::revolute, Joint::prismatic,
                                                      Joint::revolute, Joint::revolute, Joint::revolute};
    static constexpr Calls calls = {23, 16, 0};
    static Eigen::Matrix4d pose(const Q& q) { return stanford_arm::pose_tool0(q); }
    template <std::size_t N>
    static int ik(const Eigen::Matrix4d& H, const NoFree&, std::array<Q, N>& q, std::array<Flags, N>& flags) {
        return stanford_arm::ik_tool0(H, q, flags);
    }
    static void pose_and_jacobian(const Q& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, dof>& J) {
        stanford_arm::pose_and_jacobian_tool0(q, H, J);
    }
    static rt::JointLimits<dof> limits() {
        return rt::joint_limits(stanford_arm::lower_limits, stanford_arm::upper_limits);
    }
    static std::vector<Family<dof>> near_singular() {
        return {{"wrist, q5 = 1e-9", [](Q& q) { q[4] = 1e-9; }},
                {"wrist, q5 = -1e-9", [](Q& q) { q[4] = -1e-9; }},
                {"arm straight up, q2 = 1e-9", [](Q& q) { q[1] = 1e-9; }},
                {"arm straight up, q2 = 0 (the q1 branches meet)", [](Q& q) { q[1] = 0; }}};
    }
    // At q5 = 0 q4 and q6 turn about one axis: the kernel splits their sum, each half the way from the middle of its
    // limits.
    static std::vector<Family<dof>> singular() { return {{"wrist, q5 = 0", [](Q& q) { q[4] = 0; }}}; }
    static std::vector<PartlyFlagged<dof>> partly_flagged() { return {}; }
};

// --- 7R arms with one free joint ---

// tests/ik/specs/iiwa14.yaml with q3 given (free). q4 = 0 stretches the elbow, q6 = 0 lines up q5 and q7 (free
// rotation between them), q2 = 0 lines up q1 and the given q3.
struct Iiwa14 : Chain<iiwa14::dof, iiwa14::IkFlags> {
    static constexpr const char* name = "iiwa14";
    static constexpr int branches = iiwa14::ik_flange_branches;
    static constexpr int max_solutions = iiwa14::ik_flange_max_solutions;
    static constexpr std::array<Joint, dof> joints = seven_revolute;
    static constexpr std::array<int, 1> free_joints = {2};
    static constexpr Calls calls = {27, 21, 1};
    static Eigen::Matrix4d pose(const Q& q) { return iiwa14::pose_flange(q); }
    template <std::size_t N>
    static int ik(const Eigen::Matrix4d& H, const Eigen::Matrix<double, 1, 1>& free, std::array<Q, N>& q,
                  std::array<Flags, N>& flags) {
        return iiwa14::ik_flange(H, free, q, flags);
    }
    static void pose_and_jacobian(const Q& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, dof>& J) {
        iiwa14::pose_and_jacobian_flange(q, H, J);
    }
    static rt::JointLimits<dof> limits() { return rt::joint_limits(iiwa14::lower_limits, iiwa14::upper_limits); }
    static std::vector<Family<dof>> near_singular() {
        return {{"wrist, q6 = 1e-9", [](Q& q) { q[5] = 1e-9; }},
                {"wrist, q6 = -1e-9", [](Q& q) { q[5] = -1e-9; }},
                {"stretched elbow, q4 = 1e-9", [](Q& q) { q[3] = 1e-9; }},
                {"stretched elbow, q4 = 0", [](Q& q) { q[3] = 0; }},
                {"shoulder, q2 = 1e-9", [](Q& q) { q[1] = 1e-9; }},
                {"shoulder, q2 = 0 (q1 and the given q3 in line)", [](Q& q) { q[1] = 0; }}};
    }
    // At q6 = 0 q5 and q7 turn about one axis: the kernel splits their sum as on the Stanford arm.
    static std::vector<Family<dof>> singular() { return {{"wrist, q6 = 0", [](Q& q) { q[5] = 0; }}}; }
    static std::vector<PartlyFlagged<dof>> partly_flagged() { return {}; }
};

// specs/panda.yaml with joint7 given (free). joint2 = 0 lines up joint1 and joint3 (free rotation between them).
struct Panda : Chain<panda::dof, panda::IkFlags> {
    static constexpr const char* name = "panda";
    static constexpr int branches = panda::ik_flange_branches;
    static constexpr int max_solutions = panda::ik_flange_max_solutions;
    static constexpr std::array<Joint, dof> joints = seven_revolute;
    static constexpr std::array<int, 1> free_joints = {6};
    static constexpr Calls calls = {39, 28, 1};
    static Eigen::Matrix4d pose(const Q& q) { return panda::pose_flange(q); }
    template <std::size_t N>
    static int ik(const Eigen::Matrix4d& H, const Eigen::Matrix<double, 1, 1>& free, std::array<Q, N>& q,
                  std::array<Flags, N>& flags) {
        return panda::ik_flange(H, free, q, flags);
    }
    static void pose_and_jacobian(const Q& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, dof>& J) {
        panda::pose_and_jacobian_flange(q, H, J);
    }
    static rt::JointLimits<dof> limits() { return rt::joint_limits(panda::lower_limits, panda::upper_limits); }
    static std::vector<Family<dof>> near_singular() {
        return {{"shoulder, joint2 = 1e-9", [](Q& q) { q[1] = 1e-9; }},
                {"shoulder, joint2 = -1e-9", [](Q& q) { q[1] = -1e-9; }}};
    }
    // At joint2 = 0 joint1 and joint3 turn about one axis: the kernel splits their sum as on the Stanford arm.
    static std::vector<Family<dof>> singular() { return {{"shoulder, joint2 = 0", [](Q& q) { q[1] = 0; }}}; }
    static std::vector<PartlyFlagged<dof>> partly_flagged() { return {}; }
};

// Every robot here: bench/bench_ik.cpp times them all.
using Robots = std::tuple<TwoLinkArm, TwoLinkArmLimited, EulerZyz, Rpy, Scara, TowerCrane, Ur5, Ur10, Puma560,
                          Kr6R900Sixx, Irb120, StanfordArm, Iiwa14, Panda>;

// What test_ik_closed_form.cpp checks: every robot.
using Checked = Robots;

}  // namespace kingen::ik_test
