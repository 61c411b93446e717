// What a drawing shows of one configuration, in world coordinates, from the runtime's forward kinematics.
#pragma once

#include <kingen/rt/model.hpp>

#include <Eigen/Core>

#include <vector>

namespace kingen::draw {

// Where a joint moves its frame: the origin and world axis of the elementary motion it drives.
struct JointAxis {
    rt::Motion::Kind kind = rt::Motion::Kind::rotation;
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit
};

struct Scene {
    std::vector<Eigen::Matrix4d> poses;      // H_world^frame, indexed like rt::Model::frames (world first)
    std::vector<Eigen::Vector3d> points;     // indexed like rt::Model::points
    std::vector<JointAxis> joints;           // every motion a joint drives, frame by frame
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> closures;  // each loop's two ends

    // Every position the drawing marks: frame origins, points, loop ends (for the layout).
    std::vector<Eigen::Vector3d> positions() const;
};

// q has model.dof() entries (checked: throws std::invalid_argument otherwise).
Scene scene(const rt::Model& model, const Eigen::VectorXd& q);

}  // namespace kingen::draw
