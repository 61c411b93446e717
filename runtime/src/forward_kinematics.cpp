// Forward kinematics by multiplying the elementary transforms numerically in order, as KDL does.
#include "kingen/rt/forward_kinematics.hpp"

#include "checks.hpp"
#include "kingen/rt/homogeneous.hpp"
#include "kingen/rt/rotation.hpp"

#include <cassert>
#include <stdexcept>
#include <string>

namespace kingen::rt {

Eigen::Matrix4d elementary_transform(const Motion& motion, double amount) {
    switch (motion.kind) {
        case Motion::Kind::rotation:
            return homogeneous(rotation_about(motion.axis, amount), Eigen::Vector3d::Zero());
        case Motion::Kind::translation:
            return homogeneous_translation(motion.axis * amount);
    }
    assert(false && "unknown Motion::Kind");
    return Eigen::Matrix4d::Identity();
}

void forward_kinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
    assert(q.size() == model.dof());
    assert(data.poses.size() == model.frames.size() && data.positions.size() == model.points.size());
    for (std::size_t f = 0; f < model.frames.size(); ++f) {
        const Frame& frame = model.frames[f];
        Eigen::Matrix4d& H = data.poses[f];
        // Parents precede children, so the parent's pose is already final.
        H = frame.parent < 0 ? Eigen::Matrix4d::Identity() : data.poses[frame.parent];
        for (const Motion& motion : frame.motions) H = H * elementary_transform(motion, motion.amount(q));
    }
    for (std::size_t p = 0; p < model.points.size(); ++p) {
        const Point& point = model.points[p];
        const Eigen::Matrix4d& H = data.poses[point.frame];
        data.positions[p] = H.topRightCorner<3, 1>() + H.topLeftCorner<3, 3>() * point.position;
    }
}

void forward_kinematics_checked(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
    model.validate();
    if (data.poses.size() != model.frames.size() || data.positions.size() != model.points.size())
        throw std::invalid_argument("forward_kinematics: data has " + std::to_string(data.poses.size()) +
                                    " poses and " + std::to_string(data.positions.size()) +
                                    " positions, but the model has " + std::to_string(model.frames.size()) +
                                    " frames and " + std::to_string(model.points.size()) + " points");
    detail::check_joint_vector("forward_kinematics", "q", q.size(), model);
    forward_kinematics(model, data, q);
}

Eigen::Matrix4d pose(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, int frame) {
    detail::check_frame("pose", frame, model);
    Data data(model);
    forward_kinematics_checked(model, data, q);
    return data.poses[frame];
}

Eigen::Vector3d position(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, int point) {
    detail::check_point("position", point, model);
    Data data(model);
    forward_kinematics_checked(model, data, q);
    return data.positions[point];
}

}  // namespace kingen::rt
