// Reference kinematics of a URDF robot from MuJoCo and from a KDL tree (see urdf_references.hpp).
#include "urdf_references.hpp"

#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/segment.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treejnttojacsolver.hpp>
#include <mujoco/mujoco.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace kingen::urdf_tests {

namespace {

constexpr double pi = 3.14159265358979323846;

[[noreturn]] void fail(const std::string& path, const std::string& message) {
    throw std::runtime_error(path + ": " + message);
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, "cannot open");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

TiXmlDocument parse_xml(const Robot& robot) {
    TiXmlDocument document;
    document.Parse(robot.xml.c_str());
    if (document.Error()) fail(robot.path, document.ErrorDesc());
    return document;
}

// The name attributes of the <robot>'s direct children called `tag`, in document order.
std::vector<std::string> names_of(const TiXmlDocument& document, const char* tag) {
    std::vector<std::string> names;
    for (const TiXmlElement* e = document.RootElement()->FirstChildElement(tag); e; e = e->NextSiblingElement(tag)) {
        names.emplace_back(e->Attribute("name"));
    }
    return names;
}

Joint joint_of(const Robot& robot, const urdf::Joint& j) {
    Joint joint;
    joint.name = j.name;
    joint.type = j.type;
    if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::CONTINUOUS && j.type != urdf::Joint::PRISMATIC) {
        fail(robot.path, "joint '" + j.name + "' has a type the references do not handle");
    }
    const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    if (axis.norm() == 0) fail(robot.path, "joint '" + j.name + "' has a zero axis");
    joint.axis = axis.normalized();
    if (j.type == urdf::Joint::CONTINUOUS) {
        joint.lower = -pi;
        joint.upper = pi;
    } else {
        if (!j.limits) fail(robot.path, "joint '" + j.name + "' has no limits");
        joint.lower = j.limits->lower;
        joint.upper = j.limits->upper;
    }
    if (j.mimic) joint.mimic = Mimic{j.mimic->joint_name, j.mimic->multiplier, j.mimic->offset};
    return joint;
}

// The multiple of pi/12 within 1e-9 rad of an angle, or the angle itself.
double exact_angle(double radians) {
    const double step = pi / 12;
    const double multiple = std::round(radians / step) * step;
    return std::abs(radians - multiple) <= 1e-9 ? multiple : radians;
}

std::string exact_angles_text(const std::string& text) {
    std::istringstream in(text);
    std::ostringstream out;
    out.precision(17);
    double angle = 0;
    for (const char* separator = ""; in >> angle; separator = " ") out << separator << exact_angle(angle);
    return out.str();
}

// The robot's text with Angles::exact's angles rewritten (17 digits: the double itself).
std::string with_exact_angles(const Robot& robot) {
    TiXmlDocument document = parse_xml(robot);
    for (TiXmlElement* joint = document.RootElement()->FirstChildElement("joint"); joint;
         joint = joint->NextSiblingElement("joint")) {
        TiXmlElement* origin = joint->FirstChildElement("origin");
        if (const char* rpy = origin ? origin->Attribute("rpy") : nullptr)
            origin->SetAttribute("rpy", exact_angles_text(rpy));
        const std::string type = joint->Attribute("type") ? joint->Attribute("type") : "";
        TiXmlElement* mimic = joint->FirstChildElement("mimic");
        const char* offset = mimic ? mimic->Attribute("offset") : nullptr;
        if (offset && (type == "revolute" || type == "continuous")) mimic->SetAttribute("offset", exact_angles_text(offset));
    }
    TiXmlPrinter printer;
    document.Accept(&printer);
    return printer.CStr();
}

}  // namespace

Robot load_robot(const std::string& path, Angles angles) {
    Robot robot;
    robot.path = path;
    robot.xml = read_text(path);
    if (angles == Angles::exact) robot.xml = with_exact_angles(robot);
    robot.model = urdf::parseURDF(robot.xml);
    if (!robot.model) fail(path, "urdfdom cannot read it");
    const TiXmlDocument document = parse_xml(robot);
    robot.links = names_of(document, "link");
    for (const std::string& name : names_of(document, "joint")) {
        const urdf::JointConstSharedPtr j = robot.model->getJoint(name);
        if (j->type == urdf::Joint::FIXED) continue;
        robot.index[name] = robot.joints.size();
        robot.joints.push_back(joint_of(robot, *j));
    }
    for (std::size_t i = 0; i < robot.joints.size(); ++i) {
        const std::optional<Mimic>& mimic = robot.joints[i].mimic;
        if (!mimic) {
            robot.independent.push_back(i);
            continue;
        }
        const auto master = robot.index.find(mimic->master);
        if (master == robot.index.end() || robot.joints[master->second].mimic) {
            fail(path, "joint '" + robot.joints[i].name + "' mimics '" + mimic->master +
                           "', which is not an independent joint");
        }
    }
    return robot;
}

Eigen::VectorXd Robot::joint_values(const Eigen::VectorXd& q) const {
    Eigen::VectorXd values(joints.size());
    for (int i = 0; i < dof(); ++i) values[independent[i]] = q[i];
    for (std::size_t j = 0; j < joints.size(); ++j) {
        if (const std::optional<Mimic>& m = joints[j].mimic) values[j] = m->multiplier * values[index.at(m->master)] + m->offset;
    }
    return values;
}

std::pair<int, double> Robot::column(std::size_t joint) const {
    const std::optional<Mimic>& m = joints[joint].mimic;
    const std::size_t source = m ? index.at(m->master) : joint;
    const int col = static_cast<int>(std::find(independent.begin(), independent.end(), source) - independent.begin());
    return {col, m ? m->multiplier : 1.0};
}

Eigen::VectorXd random_configuration(const Robot& robot, std::mt19937_64& rng) {
    Eigen::VectorXd q(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) {
        const Joint& joint = robot.joints[robot.independent[i]];
        // An empty range (the double pendulum writes lower = upper = 0) says nothing; sampling q = 0 alone would
        // test nothing, so such a joint gets a turn either way.
        const bool empty = joint.lower >= joint.upper;
        q[i] = std::uniform_real_distribution<double>(empty ? -pi : joint.lower, empty ? pi : joint.upper)(rng);
    }
    return q;
}

// ---------------------------------------------------------------------------------------------------------------
// MuJoCo

namespace {

// The URDF as MuJoCo (2.2.2) should read it: no geometry (MuJoCo would load the meshes), every link a body of its
// own (fusestatic would merge the links on fixed joints into their parents), and inertias that break the triangle
// inequality (the xArm's) mended rather than refused; kinematics depends on neither. A moving link without mass
// would need boundmass and boundinertia too; no vendored robot has one.
std::string mujoco_urdf(const Robot& robot) {
    TiXmlDocument document = parse_xml(robot);
    TiXmlElement* root = document.RootElement();
    for (TiXmlElement* link = root->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
        for (const char* tag : {"visual", "collision"}) {
            while (TiXmlElement* e = link->FirstChildElement(tag)) link->RemoveChild(e);
        }
    }
    while (TiXmlElement* e = root->FirstChildElement("mujoco")) root->RemoveChild(e);
    TiXmlElement mujoco("mujoco");
    TiXmlElement compiler("compiler");
    compiler.SetAttribute("fusestatic", "false");
    compiler.SetAttribute("balanceinertia", "true");
    mujoco.InsertEndChild(compiler);
    root->InsertEndChild(mujoco);
    TiXmlPrinter printer;
    document.Accept(&printer);
    return printer.CStr();
}

}  // namespace

MujocoReference::MujocoReference(const Robot& robot) : robot_(robot) {
    const std::string xml = mujoco_urdf(robot);
    const char* name = "robot.urdf";
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) fail(robot.path, "MuJoCo VFS full");
    std::memcpy(vfs->filedata[vfs->nfile - 1], xml.data(), xml.size());
    char error[1000] = "";
    model_ = mj_loadXML(name, vfs.get(), error, sizeof error);
    mj_deleteVFS(vfs.get());
    if (!model_) fail(robot.path, std::string("MuJoCo: ") + error);
    data_ = mj_makeData(model_);
    for (const Joint& joint : robot.joints) {
        const int id = mj_name2id(model_, mjOBJ_JOINT, joint.name.c_str());
        if (id < 0) fail(robot.path, "MuJoCo has no joint '" + joint.name + "'");
        qpos_address_.push_back(model_->jnt_qposadr[id]);
        dof_address_.push_back(model_->jnt_dofadr[id]);
    }
    for (const std::string& link : robot.links) {
        const int id = mj_name2id(model_, mjOBJ_BODY, link.c_str());
        if (id < 0) fail(robot.path, "MuJoCo has no body '" + link + "'");
        body_[link] = id;
    }
}

MujocoReference::~MujocoReference() {
    mj_deleteData(data_);
    mj_deleteModel(model_);
}

LinkStates MujocoReference::states(const Eigen::VectorXd& q) const {
    const Eigen::VectorXd values = robot_.joint_values(q);
    for (Eigen::Index j = 0; j < values.size(); ++j) data_->qpos[qpos_address_[j]] = values[j];
    mj_kinematics(model_, data_);
    mj_comPos(model_, data_);  // mj_jacBody reads the dofs' motion axes (cdof) that mj_comPos computes
    using Rows = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;
    Rows linear(3, model_->nv), angular(3, model_->nv);
    LinkStates states;
    for (const auto& [link, body] : body_) {
        LinkState& s = states[link];
        s.pose.setIdentity();
        s.pose.topLeftCorner<3, 3>() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->xmat + 9 * body);
        s.pose.topRightCorner<3, 1>() = Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * body);
        mj_jacBody(model_, data_, linear.data(), angular.data(), body);
        s.jacobian = Eigen::MatrixXd::Zero(6, robot_.dof());
        for (std::size_t j = 0; j < robot_.joints.size(); ++j) {
            const auto [col, factor] = robot_.column(j);
            s.jacobian.block<3, 1>(0, col) += factor * linear.col(dof_address_[j]);
            s.jacobian.block<3, 1>(3, col) += factor * angular.col(dof_address_[j]);
        }
    }
    return states;
}

// ---------------------------------------------------------------------------------------------------------------
// KDL

namespace {

KDL::Frame kdl_frame(const urdf::Pose& p) {
    return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                      KDL::Vector(p.position.x, p.position.y, p.position.z));
}

// The segment of a link: its parent joint's motion about (or along) the axis through the joint origin, then the
// origin itself (KDL's Segment applies joint pose then f_tip).
KDL::Segment kdl_segment(const Robot& robot, const urdf::Joint& j) {
    const KDL::Frame origin = kdl_frame(j.parent_to_joint_origin_transform);
    if (j.type == urdf::Joint::FIXED) return KDL::Segment(j.child_link_name, KDL::Joint(j.name, KDL::Joint::Fixed), origin);
    const Eigen::Vector3d& a = robot.joints[robot.index.at(j.name)].axis;
    const KDL::Vector axis = origin.M * KDL::Vector(a.x(), a.y(), a.z());
    const KDL::Joint::JointType type = j.type == urdf::Joint::PRISMATIC ? KDL::Joint::TransAxis : KDL::Joint::RotAxis;
    return KDL::Segment(j.child_link_name, KDL::Joint(j.name, origin.p, axis, type), origin);
}

void add_children(const Robot& robot, const urdf::Link& link, KDL::Tree& tree) {
    for (const urdf::JointSharedPtr& j : link.child_joints) {
        if (!tree.addSegment(kdl_segment(robot, *j), link.name)) fail(robot.path, "KDL refused joint '" + j->name + "'");
        add_children(robot, *robot.model->getLink(j->child_link_name), tree);
    }
}

}  // namespace

KdlReference::KdlReference(const Robot& robot) : robot_(robot), tree_(robot.model->getRoot()->name) {
    add_children(robot, *robot.model->getRoot(), tree_);
    std::map<std::string, unsigned> q_number;  // joint name -> index into the tree's joint array
    for (const auto& [name, element] : tree_.getSegments()) {
        const KDL::Joint& joint = GetTreeElementSegment(element).getJoint();
        if (joint.getType() != KDL::Joint::Fixed) q_number[joint.getName()] = GetTreeElementQNr(element);
    }
    for (const Joint& joint : robot.joints) q_number_.push_back(q_number.at(joint.name));
}

LinkStates KdlReference::states(const Eigen::VectorXd& q) const {
    const Eigen::VectorXd values = robot_.joint_values(q);
    KDL::JntArray joints(tree_.getNrOfJoints());
    for (Eigen::Index j = 0; j < values.size(); ++j) joints(q_number_[j]) = values[j];
    KDL::TreeFkSolverPos_recursive fk(tree_);
    KDL::TreeJntToJacSolver jac_solver(tree_);
    KDL::Jacobian jacobian(tree_.getNrOfJoints());
    const std::string& root = robot_.model->getRoot()->name;
    LinkStates states;
    for (const std::string& link : robot_.links) {
        LinkState& s = states[link];
        s.pose.setIdentity();
        s.jacobian = Eigen::MatrixXd::Zero(6, robot_.dof());
        if (link == root) continue;  // the world frame
        KDL::Frame frame;
        if (fk.JntToCart(joints, frame, link) < 0) fail(robot_.path, "KDL has no segment '" + link + "'");
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) s.pose(r, c) = frame.M(r, c);
            s.pose(r, 3) = frame.p(r);
        }
        // KDL's tree Jacobian: the velocity of the segment's tip (the link origin), in the root's coordinates.
        if (jac_solver.JntToJac(joints, jacobian, link) < 0) fail(robot_.path, "KDL cannot differentiate '" + link + "'");
        for (std::size_t j = 0; j < robot_.joints.size(); ++j) {
            const auto [col, factor] = robot_.column(j);
            s.jacobian.col(col) += factor * jacobian.data.col(q_number_[j]);
        }
    }
    return states;
}

}  // namespace kingen::urdf_tests
