// Reference kinematics of a URDF robot from two independent libraries (MuJoCo and a KDL tree), for tests.
#pragma once

#include <Eigen/Core>
#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <kdl/tree.hpp>

#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

struct mjModel_;
struct mjData_;

namespace kingen::urdf_tests {

// <mimic joint=master multiplier=m offset=o/>: the joint's value is m * q_master + o.
struct Mimic {
    std::string master;
    double multiplier = 1;
    double offset = 0;
};

// A non-fixed URDF joint, as urdfdom read it (axis normalised here; URDF does not require a unit axis).
struct Joint {
    std::string name;
    int type = 0;  // urdf::Joint::REVOLUTE, CONTINUOUS or PRISMATIC
    Eigen::Vector3d axis;
    double lower = 0;  // continuous joints: -pi
    double upper = 0;  // continuous joints: pi
    std::optional<Mimic> mimic;
};

// A URDF file: urdfdom's model, its non-fixed joints in document order (the order ROS uses), and which of them are
// independent (q holds one value per independent joint, in that order).
struct Robot {
    std::string path;
    std::string xml;  // the file's text, its angles rewritten for Angles::exact
    urdf::ModelInterfaceSharedPtr model;
    std::vector<std::string> links;         // every link, in document order
    std::vector<Joint> joints;              // non-fixed joints, in document order
    std::vector<std::size_t> independent;   // indices into joints of the joints without mimic
    std::map<std::string, std::size_t> index;  // joint name -> index into joints

    int dof() const { return static_cast<int>(independent.size()); }
    // The value of every non-fixed joint (indexed like joints), mimic joints computed from their masters.
    Eigen::VectorXd joint_values(const Eigen::VectorXd& q) const;
    // The column of q a joint's velocity adds to, and the factor (a mimic joint: its master's, times multiplier).
    std::pair<int, double> column(std::size_t joint) const;
};

// How the references read the file's angles: as written, or by kingen's exactness rule (urdf/exact_angle.hpp):
// every joint origin's rpy angle, and every revolute mimic offset, within 1e-9 rad of a multiple of pi/12 as that
// multiple (1.57079632679 as pi/2). The rule is restated here, so that the references depend on no kingen code.
enum class Angles { as_written, exact };

// Reads and checks a URDF file (throws std::runtime_error naming the file on failure).
Robot load_robot(const std::string& path, Angles angles = Angles::as_written);

// Joint values uniformly within the limits of each independent joint (continuous, or an empty range: [-pi, pi]).
Eigen::VectorXd random_configuration(const Robot& robot, std::mt19937_64& rng);

// A link's world pose and geometric Jacobian: 6 x dof, rows 0-2 the linear velocity of the link origin, rows 3-5
// the angular velocity, both in world (root link) coordinates.
struct LinkState {
    Eigen::Matrix4d pose;
    Eigen::MatrixXd jacobian;
};
using LinkStates = std::map<std::string, LinkState>;  // by link name, every link

// MuJoCo's kinematics of the robot: mj_loadXML of the URDF without geometry, fixed links kept as bodies. Holds a
// reference to the robot, which must outlive it.
class MujocoReference {
public:
    explicit MujocoReference(const Robot& robot);
    ~MujocoReference();
    MujocoReference(const MujocoReference&) = delete;
    MujocoReference& operator=(const MujocoReference&) = delete;
    LinkStates states(const Eigen::VectorXd& q) const;

private:
    const Robot& robot_;
    mjModel_* model_ = nullptr;
    mjData_* data_ = nullptr;
    std::vector<int> qpos_address_;  // per robot joint
    std::vector<int> dof_address_;   // per robot joint
    std::map<std::string, int> body_;  // link name -> body id
};

// KDL's kinematics of the robot: a KDL::Tree built from urdfdom's model, one segment per link. Holds a reference to
// the robot, which must outlive it.
class KdlReference {
public:
    explicit KdlReference(const Robot& robot);
    LinkStates states(const Eigen::VectorXd& q) const;

private:
    const Robot& robot_;
    KDL::Tree tree_;
    std::vector<unsigned> q_number_;  // per robot joint: its index in the tree's joint array
};

}  // namespace kingen::urdf_tests
