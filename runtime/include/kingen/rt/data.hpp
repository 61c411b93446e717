// Workspace for evaluating one Model (Pinocchio-style Data): sized once, so evaluation never allocates.
#pragma once

#include "kingen/rt/model.hpp"

#include <Eigen/Core>

#include <vector>

namespace kingen::rt {

struct Data {
    explicit Data(const Model& model);

    std::vector<Eigen::Matrix4d> poses;      // H_world^frame, indexed like Model::frames
    std::vector<Eigen::Vector3d> positions;  // world coordinates, indexed like Model::points
};

}  // namespace kingen::rt
