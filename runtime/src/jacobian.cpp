// Geometric Jacobians column by column from the world axes of the motions, as KDL's ChainJntToJacSolver.
#include "kingen/rt/jacobian.hpp"

#include "checks.hpp"
#include "kingen/rt/forward_kinematics.hpp"

#include <Eigen/Geometry>  // cross

#include <cassert>

namespace kingen::rt {

namespace {

// Adds every motion on the path from the world to `frame` to the columns of its joints, for the
// world point p moving with that frame. Order does not matter (the columns are sums), so the path
// is walked upwards, each frame's motions from its parent's pose in data.
void add_motions(const Model& model, const Data& data, const Eigen::Ref<const Eigen::VectorXd>& q, int frame,
                 const Eigen::Vector3d& p, Eigen::Ref<Jacobian> J) {
    for (int f = frame; f > 0; f = model.frames[f].parent) {
        Eigen::Matrix4d H = data.poses[model.frames[f].parent];  // world pose before the motion
        for (const Motion& motion : model.frames[f].motions) {
            const Eigen::Vector3d axis = H.topLeftCorner<3, 3>() * motion.axis;
            Vector6d column;
            if (motion.kind == Motion::Kind::rotation)
                column << axis.cross(p - H.topRightCorner<3, 1>()), axis;
            else
                column << axis, Eigen::Vector3d::Zero();
            for (const auto& [joint, coefficient] : motion.amount.terms) J.col(joint) += coefficient * column;
            H = H * elementary_transform(motion, motion.amount(q));
        }
    }
}

// [R^T J_v; R^T J_omega], column by column so that the products need no heap temporary.
void to_body(const Eigen::Matrix4d& pose, Eigen::Ref<Jacobian> J) {
    const Eigen::Matrix3d Rt = pose.topLeftCorner<3, 3>().transpose();
    for (Eigen::Index j = 0; j < J.cols(); ++j) {
        J.col(j).head<3>() = Rt * J.col(j).head<3>();
        J.col(j).tail<3>() = Rt * J.col(j).tail<3>();
    }
}

using HotPath = void (*)(const Model&, Data&, const Eigen::Ref<const Eigen::VectorXd>&, int, Eigen::Ref<Jacobian>);

// The one-offs' common part, after their index check.
Jacobian evaluate(const char* function, HotPath hot_path, const Model& model,
                  const Eigen::Ref<const Eigen::VectorXd>& q, int index) {
    model.validate();
    detail::check_joint_vector(function, "q", q.size(), model);
    Data data(model);
    Jacobian J(6, model.dof());
    hot_path(model, data, q, index, J);
    return J;
}

}  // namespace

void frame_jacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q, int frame,
                    Eigen::Ref<Jacobian> J) {
    assert(frame >= 0 && static_cast<std::size_t>(frame) < model.frames.size() && J.cols() == model.dof());
    forward_kinematics(model, data, q);
    J.setZero();
    add_motions(model, data, q, frame, data.poses[frame].topRightCorner<3, 1>(), J);
}

void point_jacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q, int point,
                    Eigen::Ref<Jacobian> J) {
    assert(point >= 0 && static_cast<std::size_t>(point) < model.points.size() && J.cols() == model.dof());
    forward_kinematics(model, data, q);
    J.setZero();
    add_motions(model, data, q, model.points[point].frame, data.positions[point], J);
}

void frame_body_jacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q, int frame,
                         Eigen::Ref<Jacobian> J) {
    frame_jacobian(model, data, q, frame, J);
    to_body(data.poses[frame], J);
}

void point_body_jacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q, int point,
                         Eigen::Ref<Jacobian> J) {
    point_jacobian(model, data, q, point, J);
    to_body(data.poses[model.points[point].frame], J);
}

Jacobian jacobian(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, int frame) {
    detail::check_frame("jacobian", frame, model);
    return evaluate("jacobian", frame_jacobian, model, q, frame);
}

Jacobian point_jacobian(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, int point) {
    detail::check_point("point_jacobian", point, model);
    return evaluate("point_jacobian", point_jacobian, model, q, point);
}

Jacobian body_jacobian(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, int frame) {
    detail::check_frame("body_jacobian", frame, model);
    return evaluate("body_jacobian", frame_body_jacobian, model, q, frame);
}

Jacobian point_body_jacobian(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, int point) {
    detail::check_point("point_body_jacobian", point, model);
    return evaluate("point_body_jacobian", point_body_jacobian, model, q, point);
}

}  // namespace kingen::rt
