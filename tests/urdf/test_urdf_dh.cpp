// The UR5 and Panda kernels kingen generates from their URDFs equal those from the makers' DH tables in specs/,
// up to constant base and tool transforms: H_urdf(q) = B · H_dh(q) · T, and the Jacobians accordingly.
#include "panda.hpp"
#include "panda_arm.hpp"
#include "panda_dh.hpp"
#include "ur5.hpp"
#include "ur5_dh.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

namespace {

constexpr int configurations = 1000;
constexpr double tolerance = 1e-12;
constexpr double pi = 3.14159265358979323846;

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// The geometric Jacobian (rows v, w; world coordinates) of a frame T further along: its origin sits at R·p from
// the first frame's, R the first frame's orientation and p T's translation; the base B turns both rows.
Eigen::MatrixXd moved_jacobian(const Eigen::Matrix4d& B, const Eigen::Matrix4d& H, const Eigen::MatrixXd& J,
                               const Eigen::Vector3d& p) {
    const Eigen::Vector3d r = H.topLeftCorner<3, 3>() * p;
    Eigen::MatrixXd out(6, J.cols());
    for (Eigen::Index c = 0; c < J.cols(); ++c) {
        const Eigen::Vector3d w = J.block<3, 1>(3, c);
        out.block<3, 1>(0, c) = B.topLeftCorner<3, 3>() * (J.block<3, 1>(0, c) + w.cross(r));
        out.block<3, 1>(3, c) = B.topLeftCorner<3, 3>() * w;
    }
    return out;
}

}  // namespace

TEST_CASE("ur5.urdf equals specs/ur5.yaml: tool0 = Rz(pi) · DH tool0", "[urdf][dh][ur5]") {
    // B: the URDF's base_link faces the other way from the DH base (at q = 0 the URDF arm reaches along +x, the
    // DH arm, with a2 = -0.425 and a3 = -0.39225, along -x). The URDF says so itself: its link 'base'
    // (base_link-base_fixed_joint, rpy 0 0 -pi) is ROS-Industrial's frame of the controller's base, the DH base.
    Eigen::Matrix4d B = Eigen::Matrix4d::Identity();
    B.topLeftCorner<2, 2>() = -Eigen::Matrix2d::Identity();
    // T = I: the URDF's tool0 is ROS-Industrial's tool flange frame, which the DH table's last frame is too (the
    // file turns wrist_3_link by rpy -1.57079632679 0 0 into it, which kingen reads as -pi/2).
    const Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    REQUIRE(ur5::joint_names == std::array<std::string_view, 6>{"shoulder_pan_joint", "shoulder_lift_joint",
                                                                 "elbow_joint", "wrist_1_joint", "wrist_2_joint",
                                                                 "wrist_3_joint"});
    const Eigen::Matrix<double, 6, 1> zero = Eigen::Matrix<double, 6, 1>::Zero();
    CHECK(ur5::pose_base(zero) == B);  // exactly: sin(-pi) is 0 in the header

    std::mt19937_64 rng(6);
    std::uniform_real_distribution<double> angle(-pi, pi);
    double worst_pose = 0, worst_jacobian = 0;
    for (int n = 0; n < configurations; ++n) {
        Eigen::Matrix<double, 6, 1> q;
        for (int i = 0; i < 6; ++i) q[i] = angle(rng);  // the URDF's joints are the DH table's q1 ... q6, in order
        const Eigen::Matrix4d H_dh = ur5_dh::pose_tool0(q);
        worst_pose = std::max(worst_pose, max_abs(ur5::pose_tool0(q) - B * H_dh * T));
        worst_jacobian =
            std::max(worst_jacobian, max_abs(ur5::jacobian_tool0(q) - moved_jacobian(B, H_dh, ur5_dh::jacobian_tool0(q),
                                                                                     T.topRightCorner<3, 1>())));
    }
    WARN("ur5: worst |URDF - B DH T|: pose " << worst_pose << ", Jacobian " << worst_jacobian);
    CHECK(worst_pose <= tolerance);
    CHECK(worst_jacobian <= tolerance);
}

TEST_CASE("panda.urdf equals specs/panda.yaml: panda_link<i> = DH link<i>, panda_link8 = flange", "[urdf][dh][panda]") {
    // B = I: the URDF is written from the same modified DH table, each panda_link<i> at DH frame link<i>; T = I for
    // panda_link8 (panda_joint8, xyz 0 0 0.107) and the DH tool flange (Tz(0.107)). The URDF's leaf panda_hand_tcp,
    // whose Jacobian it has, is the flange followed by panda_hand_joint (rpy 0 0 -pi/4) and panda_hand_tcp_joint
    // (xyz 0 0 0.1034).
    Eigen::Matrix4d T_tcp = Eigen::Matrix4d::Identity();
    T_tcp.topLeftCorner<3, 3>() = Eigen::AngleAxisd(-pi / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T_tcp(2, 3) = 0.1034;
    using Q_urdf = Eigen::Matrix<double, 8, 1>;  // panda_joint1 ... 7 (the DH table's joint1 ... 7), the finger
    using Q_dh = Eigen::Matrix<double, 7, 1>;
    const std::pair<Eigen::Matrix4d (*)(const Q_urdf&, const panda::Params&) noexcept,
                    Eigen::Matrix4d (*)(const Q_dh&, const panda_dh::Params&) noexcept>
        same[] = {{&panda::pose_panda_link1<double>, &panda_dh::pose_link1<double>},
                  {&panda::pose_panda_link2<double>, &panda_dh::pose_link2<double>},
                  {&panda::pose_panda_link3<double>, &panda_dh::pose_link3<double>},
                  {&panda::pose_panda_link4<double>, &panda_dh::pose_link4<double>},
                  {&panda::pose_panda_link5<double>, &panda_dh::pose_link5<double>},
                  {&panda::pose_panda_link6<double>, &panda_dh::pose_link6<double>},
                  {&panda::pose_panda_link7<double>, &panda_dh::pose_link7<double>},
                  {&panda::pose_panda_link8<double>, &panda_dh::pose_flange<double>}};
    REQUIRE(panda::joint_names[7] == "panda_finger_joint1");

    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> angle(-pi, pi), finger(0, 0.04);
    double worst_pose = 0, worst_jacobian = 0;
    for (int n = 0; n < configurations; ++n) {
        Q_dh q;
        for (int i = 0; i < 7; ++i) q[i] = angle(rng);
        Q_urdf q_urdf;
        q_urdf << q, finger(rng);
        for (const auto& [urdf, dh] : same) worst_pose = std::max(worst_pose, max_abs(urdf(q_urdf, {}) - dh(q, {})));
        const Eigen::Matrix4d H_flange = panda_dh::pose_flange(q);
        worst_pose = std::max(worst_pose, max_abs(panda::pose_panda_hand_tcp(q_urdf) - H_flange * T_tcp));
        Eigen::MatrixXd J_dh(6, 8);
        J_dh << panda_dh::jacobian_flange(q), Eigen::Matrix<double, 6, 1>::Zero();  // the finger moves no hand
        worst_jacobian = std::max(worst_jacobian, max_abs(panda::jacobian_panda_hand_tcp(q_urdf) -
                                                          moved_jacobian(Eigen::Matrix4d::Identity(), H_flange, J_dh,
                                                                         T_tcp.topRightCorner<3, 1>())));
    }
    WARN("panda: worst |URDF - DH|: poses of links 1-8 and the TCP " << worst_pose << ", TCP Jacobian "
                                                                      << worst_jacobian);
    CHECK(worst_pose <= tolerance);
    CHECK(worst_jacobian <= tolerance);
}

TEST_CASE("panda.urdf up to panda_link8 (TIP) is the DH table's arm: 7 joints, the flange a leaf with its Jacobian",
          "[urdf][dh][panda]") {
    static_assert(panda_arm::dof == 7 && panda_arm::mimic_joints.empty());
    CHECK(panda_arm::joint_names.back() == "panda_joint7");
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> angle(-pi, pi);
    double worst_pose = 0, worst_jacobian = 0;
    for (int n = 0; n < configurations; ++n) {
        Eigen::Matrix<double, 7, 1> q;
        for (int i = 0; i < 7; ++i) q[i] = angle(rng);
        worst_pose = std::max(worst_pose, max_abs(panda_arm::pose_panda_link8(q) - panda_dh::pose_flange(q)));
        worst_jacobian = std::max(worst_jacobian, max_abs(panda_arm::jacobian_panda_link8(q) - panda_dh::jacobian_flange(q)));
    }
    WARN("panda arm (TIP panda_link8): worst |URDF - DH| pose " << worst_pose << ", Jacobian " << worst_jacobian);
    CHECK(worst_pose <= tolerance);
    CHECK(worst_jacobian <= tolerance);
}
