// Checks a header kingen generated from a URDF against the file: its joints, mimic joints and limits against
// urdfdom's reading, every link's pose and every leaf's Jacobian against MuJoCo and KDL (urdf_references.hpp).
// A test translation unit states its header with KINGEN_URDF_TEST_HEADER(Name, ns).
#pragma once

#include "kernel_tables.hpp"
#include "urdf_references.hpp"

#include "kingen/model/build.hpp"
#include "kingen/urdf/read.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

// struct Name: KINGEN_TEST_HEADER's view of namespace ns (dof, joint_names, Tables<S>, ...) and what a header
// says of the robot description it was generated from.
#define KINGEN_URDF_TEST_HEADER(Name, ns)                                       \
    KINGEN_TEST_HEADER(Name##Tables, ns);                                       \
    struct Name : Name##Tables {                                                \
        static constexpr const auto& mimic_joints = ns::mimic_joints;          \
        static constexpr const auto& lower_limits = ns::lower_limits;          \
        static constexpr const auto& upper_limits = ns::upper_limits;          \
        static constexpr const auto& velocity_limits = ns::velocity_limits;    \
    }

namespace kingen::urdf_tests {

inline constexpr int configurations = 1000;
inline constexpr double tolerance = 1e-12;
// The reader turns angles within 1e-9 of a multiple of pi/12 into that multiple (urdf/exact_angle.hpp): a limit or
// offset may differ from the file's number by that much, and a link, at a metre's reach, move by about as much.
inline constexpr double snapping = 1e-9;
inline constexpr double infinity = std::numeric_limits<double>::infinity();

inline Robot vendored_robot(const std::string& file, Angles angles = Angles::as_written) {
    return load_robot(KINGEN_TEST_DATA_DIR "/robots/" + file, angles);
}

// The position in the header's q of each independent joint of `robot` (in robot.independent's order), by name.
template <class Kin>
std::vector<int> q_columns(const Robot& robot) {
    std::vector<int> columns;
    for (std::size_t i : robot.independent) {
        const auto found = std::find(Kin::joint_names.begin(), Kin::joint_names.end(), robot.joints[i].name);
        INFO("joint " << robot.joints[i].name);
        REQUIRE(found != Kin::joint_names.end());
        columns.push_back(static_cast<int>(found - Kin::joint_names.begin()));
    }
    return columns;
}

// joint_names: the independent joints in document order; mimic_joints: the <mimic> elements in document order;
// the limits: the <limit>s, infinite for continuous joints and where a <limit> says nothing (lower = upper,
// velocity 0; read.hpp).
template <class Kin>
void check_joints_and_limits(const Robot& robot) {
    REQUIRE(Kin::dof == robot.dof());
    for (int k = 0; k < Kin::dof; ++k) {
        const Joint& joint = robot.joints[robot.independent[static_cast<std::size_t>(k)]];
        INFO("q[" << k << "] = joint " << joint.name);
        CHECK(Kin::joint_names[static_cast<std::size_t>(k)] == joint.name);
        const ::urdf::JointLimitsSharedPtr& limits = robot.model->getJoint(joint.name)->limits;
        const bool bounded = joint.type != ::urdf::Joint::CONTINUOUS && limits->lower != limits->upper;
        const std::size_t i = static_cast<std::size_t>(k);
        if (bounded) {
            CHECK(std::abs(Kin::lower_limits[i] - limits->lower) <= snapping);
            CHECK(std::abs(Kin::upper_limits[i] - limits->upper) <= snapping);
        } else {
            CHECK(Kin::lower_limits[i] == -infinity);
            CHECK(Kin::upper_limits[i] == infinity);
        }
        CHECK(Kin::velocity_limits[i] == (limits && limits->velocity != 0 ? limits->velocity : infinity));
    }
    std::vector<const Joint*> mimics;
    for (const Joint& joint : robot.joints)
        if (joint.mimic) mimics.push_back(&joint);
    REQUIRE(Kin::mimic_joints.size() == mimics.size());
    auto mimic = mimics.begin();
    for (const auto& header : Kin::mimic_joints) {  // not indexed: most headers' table is empty
        const Joint* const joint = *mimic++;
        INFO("mimic joint " << joint->name);
        CHECK(header.name == joint->name);
        REQUIRE(header.master >= 0);
        REQUIRE(header.master < Kin::dof);
        CHECK(Kin::joint_names[static_cast<std::size_t>(header.master)] == joint->mimic->master);
        CHECK(header.multiplier == joint->mimic->multiplier);
        CHECK(std::abs(header.offset - joint->mimic->offset) <= snapping);
    }
}

// The URDF link each kernel target (a frame, named by its identifier) stands for.
inline std::map<std::string, std::string> links_of_targets(const Robot& robot) {
    const model::Model m = model::build(urdf::load(robot.path));
    std::map<std::string, std::string> links;
    for (const model::Frame& frame : m.frames) links[frame.name] = frame.original_name;
    return links;
}

// The links without child joints, whose Jacobians the header has (no `outputs:` in an imported spec).
inline std::set<std::string> leaves(const Robot& robot) {
    std::set<std::string> out;
    for (const std::string& link : robot.links)
        if (robot.model->getLink(link)->child_joints.empty()) out.insert(link);
    return out;
}

// A reference's link states, and how close the header must come to them.
struct Reference {
    std::string name;
    std::function<LinkStates(const Eigen::VectorXd&)> states;
    double tolerance;
    double worst_pose = 0, worst_jacobian = 0;  // the largest |kingen - reference| seen
};

// Every pose kernel (every link has one, but a root link named "world": kingen's world frame itself) and every
// Jacobian kernel (one per leaf) against MuJoCo and KDL at `configurations` random configurations. To 1e-12
// against references that read the file's angles as kingen does (Angles::exact: the same robot), and to the
// snapping's 1e-9 against references that read them as written, the difference kingen's exactness rule makes.
template <class Kin>
void check_against_references(const std::string& file) {
    using Q = Eigen::Matrix<double, Kin::dof, 1>;
    const Robot robot = vendored_robot(file, Angles::exact);
    const Robot as_written = vendored_robot(file, Angles::as_written);
    const auto& poses = Kin::template Tables<double>::pose().entries;
    const auto& jacobians = Kin::template Tables<double>::jacobian().entries;
    const std::map<std::string, std::string> link_of = links_of_targets(robot);
    const std::string root = robot.model->getRoot()->name;

    std::set<std::string> posed, differentiated;
    for (const auto& entry : poses) posed.insert(link_of.at(std::string(entry.target)));
    for (const auto& entry : jacobians) differentiated.insert(link_of.at(std::string(entry.target)));
    std::set<std::string> links(robot.links.begin(), robot.links.end());
    if (root == "world") links.erase(root);
    CHECK(posed == links);
    CHECK(differentiated == leaves(robot));

    const std::vector<int> column = q_columns<Kin>(robot);
    const MujocoReference mujoco(robot), mujoco_as_written(as_written);
    const KdlReference kdl(robot), kdl_as_written(as_written);
    std::vector<Reference> references = {
        {"MuJoCo", [&](const Eigen::VectorXd& q) { return mujoco.states(q); }, tolerance},
        {"KDL", [&](const Eigen::VectorXd& q) { return kdl.states(q); }, tolerance},
        {"MuJoCo (angles as written)", [&](const Eigen::VectorXd& q) { return mujoco_as_written.states(q); }, snapping},
        {"KDL (angles as written)", [&](const Eigen::VectorXd& q) { return kdl_as_written.states(q); }, snapping}};
    std::mt19937_64 rng(20240613);
    double largest_jacobian = 0;
    for (int n = 0; n < configurations; ++n) {
        const Eigen::VectorXd q_robot = random_configuration(robot, rng);
        Q q;
        for (std::size_t i = 0; i < column.size(); ++i) q[column[i]] = q_robot[static_cast<Eigen::Index>(i)];
        for (Reference& reference : references) {
            const LinkStates states = reference.states(q_robot);
            if (root == "world") CHECK(states.at(root).pose == Eigen::Matrix4d::Identity());
            for (const auto& entry : poses) {
                const Eigen::Matrix4d H = entry.function(q, {});
                const Eigen::Matrix4d& expected = states.at(link_of.at(std::string(entry.target))).pose;
                reference.worst_pose = std::max(reference.worst_pose, (H - expected).cwiseAbs().maxCoeff());
            }
            for (const auto& entry : jacobians) {
                const Eigen::MatrixXd J = entry.function(q, {});
                // The reference's columns follow robot.independent; the header's its q.
                const Eigen::MatrixXd& by_joint = states.at(link_of.at(std::string(entry.target))).jacobian;
                Eigen::MatrixXd expected(6, Kin::dof);
                for (std::size_t i = 0; i < column.size(); ++i)
                    expected.col(column[i]) = by_joint.col(static_cast<Eigen::Index>(i));
                reference.worst_jacobian = std::max(reference.worst_jacobian, (J - expected).cwiseAbs().maxCoeff());
                largest_jacobian = std::max(largest_jacobian, J.cwiseAbs().maxCoeff());
            }
        }
    }
    std::ostringstream figures;
    for (const Reference& r : references)
        figures << "; " << r.name << ": pose " << r.worst_pose << ", Jacobian " << r.worst_jacobian;
    WARN(file << ": " << poses.size() << " pose kernels, " << jacobians.size()
              << " Jacobian kernels; worst |kingen - reference|" << figures.str());
    for (const Reference& r : references) {
        INFO(r.name);
        CHECK(r.worst_pose <= r.tolerance);
        CHECK(r.worst_jacobian <= r.tolerance);
    }
    CHECK(largest_jacobian > 0.1);  // the Jacobians compared are not all zero
}

}  // namespace kingen::urdf_tests
