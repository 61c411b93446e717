// UR5 and Panda pose, Jacobian and J̇q̇ kernels against KDL chains built here from the makers' published DH tables
// (not from kingen's specs), and the Panda against its URDF from example-robot-data (tests/data/robots/panda.urdf).
#include "panda.hpp"
#include "ur5.hpp"

#include "kdl_dh_chains.hpp"
#include "test_support.hpp"

#include "kingen/model/build.hpp"

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntarrayvel.hpp>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace kt = kingen::kernel_tests;
using kt::panda_dh_chain;
using kt::ur5_dh_chain;

namespace {

// The URDF's joints from `root` to `tip`: each joint's origin as a fixed segment, then its rotation.
KDL::Chain urdf_chain(const std::string& path, const std::string& root, const std::string& tip) {
    INFO("URDF file " << path);
    REQUIRE(std::filesystem::exists(path));
    const urdf::ModelInterfaceSharedPtr robot = urdf::parseURDFFile(path);
    REQUIRE(robot);
    std::vector<urdf::JointConstSharedPtr> joints;  // tip to root
    for (urdf::LinkConstSharedPtr link = robot->getLink(tip); link && link->name != root; link = link->getParent()) {
        REQUIRE(link->parent_joint);
        joints.push_back(link->parent_joint);
    }
    KDL::Chain chain;
    for (auto joint = joints.rbegin(); joint != joints.rend(); ++joint) {
        const urdf::Pose& o = (*joint)->parent_to_joint_origin_transform;
        const KDL::Rotation rotation = KDL::Rotation::Quaternion(o.rotation.x, o.rotation.y, o.rotation.z, o.rotation.w);
        chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed),
                                      KDL::Frame(rotation, KDL::Vector(o.position.x, o.position.y, o.position.z))));
        if ((*joint)->type == urdf::Joint::FIXED) continue;
        REQUIRE((*joint)->type == urdf::Joint::REVOLUTE);
        const urdf::Vector3& axis = (*joint)->axis;
        chain.addSegment(KDL::Segment(KDL::Joint(KDL::Vector::Zero(), KDL::Vector(axis.x, axis.y, axis.z), KDL::Joint::RotAxis)));
    }
    return chain;
}

Eigen::Matrix<double, 3, 4> top_rows(const KDL::Frame& f) {
    Eigen::Matrix<double, 3, 4> m;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) m(r, c) = f.M(r, c);
        m(r, 3) = f.p(r);
    }
    return m;
}

// Calls compare(q, joints) at random configurations within the spec's joint limits (the spec supplies only the
// limits), q and joints holding the same values.
template <class Compare>
void at_random_configurations(const KDL::Chain& chain, const std::string& spec, Compare&& compare) {
    const kingen::model::Model m = kingen::model::load(spec);
    REQUIRE(chain.getNrOfJoints() == static_cast<unsigned>(m.dof()));
    KDL::JntArray joints(chain.getNrOfJoints());
    kt::ConfigurationSampler sample(m);
    for (int n = 0; n < kt::configurations; ++n) {
        const Eigen::VectorXd q = sample();
        joints.data = q;
        compare(q, joints);
    }
}

// The named pose kernels against KDL's pose after the given number of segments, on all 12 non-constant entries.
template <class PoseKernels>
void check_against_kdl(const KDL::Chain& chain, const PoseKernels& kernels,
                       const std::vector<std::pair<std::string, unsigned>>& frames_at_segment, const std::string& spec) {
    std::vector<const typename PoseKernels::value_type*> entries;
    for (const auto& [frame, segment] : frames_at_segment) {
        const auto k = std::find_if(kernels.begin(), kernels.end(), [&](const auto& k) { return k.target == frame; });
        INFO("frame " << frame);
        REQUIRE(k != kernels.end());
        REQUIRE(segment <= chain.getNrOfSegments());
        entries.push_back(&*k);
    }
    KDL::ChainFkSolverPos_recursive solver(chain);
    KDL::Frame pose;
    kt::Worst worst;
    at_random_configurations(chain, spec, [&](const Eigen::VectorXd& q, const KDL::JntArray& joints) {
        for (std::size_t i = 0; i < entries.size(); ++i) {
            REQUIRE(solver.JntToCart(joints, pose, static_cast<int>(frames_at_segment[i].second)) >= 0);
            worst.update(kt::deviation(entries[i]->function(q, {}).template topRows<3>(), top_rows(pose)),
                         std::string(entries[i]->name), q);
        }
    });
    kt::report("pose kernels vs KDL", worst, 1e-12);
}

// The chain tip's jacobian kernel against ChainJntToJacSolver, and its J̇q̇ kernel (random rates) against
// ChainJntToJacDotSolver. KDL's Jacobian takes the velocity of the tip origin and expresses both halves in the
// base frame, rows vx vy vz wx wy wz; its J̇q̇ solver defaults to that ("hybrid") representation: ours, exactly.
template <class Jacobian, class JacobianDot>
void check_jacobian_against_kdl(const KDL::Chain& chain, const std::string& tip, Jacobian jacobian,
                                JacobianDot jacobian_dot_qdot, const std::string& spec) {
    KDL::ChainJntToJacSolver jacobian_solver(chain);
    KDL::ChainJntToJacDotSolver dot_solver(chain);
    KDL::Jacobian J(chain.getNrOfJoints());
    KDL::JntArrayVel state(chain.getNrOfJoints());
    KDL::Twist dot;
    kt::RateSampler rates(static_cast<int>(chain.getNrOfJoints()));
    kt::Worst worst_jacobian, worst_dot;
    at_random_configurations(chain, spec, [&](const Eigen::VectorXd& q, const KDL::JntArray& joints) {
        REQUIRE(jacobian_solver.JntToJac(joints, J) >= 0);
        worst_jacobian.update(kt::deviation(jacobian(q, {}), J.data), "jacobian_" + tip, q);
        state.q = joints;
        state.qdot.data = rates();
        REQUIRE(dot_solver.JntToJacDot(state, dot) >= 0);
        Eigen::Matrix<double, 6, 1> kdl_dot;
        for (int i = 0; i < 6; ++i) kdl_dot[i] = dot(i);
        worst_dot.update(kt::deviation(jacobian_dot_qdot(q, state.qdot.data, {}), kdl_dot), "jacobian_dot_qdot_" + tip,
                         q);
    });
    kt::report("jacobian vs KDL ChainJntToJacSolver", worst_jacobian, 1e-12);
    kt::report("jacobian_dot_qdot vs KDL ChainJntToJacDotSolver", worst_dot, 1e-12);
}

const std::string specs = KINGEN_SPECS_DIR;

}  // namespace

TEST_CASE("ur5: pose kernels of tool0 and every intermediate frame equal KDL's standard DH chain", "[kernels][kdl]") {
    check_against_kdl(ur5_dh_chain(), ur5::pose_kernels<double>,
                      {{"shoulder", 1}, {"upper_arm", 2}, {"forearm", 3}, {"wrist_1", 4}, {"wrist_2", 5}, {"tool0", 6}},
                      specs + "/ur5.yaml");
}

TEST_CASE("panda: flange pose kernel equals KDL's modified DH chain", "[kernels][kdl]") {
    const KDL::Chain chain = panda_dh_chain();
    check_against_kdl(chain, panda::pose_kernels<double>, {{"flange", chain.getNrOfSegments()}}, specs + "/panda.yaml");
}

TEST_CASE("panda: flange pose kernel equals KDL's chain from the URDF's panda_link8", "[kernels][kdl][urdf]") {
    const KDL::Chain chain = urdf_chain(KINGEN_TEST_DATA_DIR "/robots/panda.urdf", "panda_link0", "panda_link8");
    check_against_kdl(chain, panda::pose_kernels<double>, {{"flange", chain.getNrOfSegments()}}, specs + "/panda.yaml");
}

TEST_CASE("ur5: jacobian and Jdot qdot kernels of tool0 equal KDL's solvers on the standard DH chain",
          "[kernels][kdl][jacobian]") {
    check_jacobian_against_kdl(ur5_dh_chain(), "tool0", ur5::jacobian_tool0<double>,
                               ur5::jacobian_dot_qdot_tool0<double>, specs + "/ur5.yaml");
}

TEST_CASE("panda: jacobian and Jdot qdot kernels of the flange equal KDL's solvers on the modified DH chain",
          "[kernels][kdl][jacobian]") {
    check_jacobian_against_kdl(panda_dh_chain(), "flange", panda::jacobian_flange<double>,
                               panda::jacobian_dot_qdot_flange<double>, specs + "/panda.yaml");
}

TEST_CASE("panda: jacobian and Jdot qdot kernels of the flange equal KDL's solvers on the URDF's chain",
          "[kernels][kdl][jacobian][urdf]") {
    const KDL::Chain chain = urdf_chain(KINGEN_TEST_DATA_DIR "/robots/panda.urdf", "panda_link0", "panda_link8");
    check_jacobian_against_kdl(chain, "flange", panda::jacobian_flange<double>, panda::jacobian_dot_qdot_flange<double>,
                               specs + "/panda.yaml");
}
