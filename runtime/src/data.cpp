// Data's constructor: one slot per frame and per point of the model.
#include "kingen/rt/data.hpp"

namespace kingen::rt {

// Identity / zero rather than uninitialized, so a frame not yet evaluated reads as something sane.
Data::Data(const Model& model)
    : poses(model.frames.size(), Eigen::Matrix4d::Identity()),
      positions(model.points.size(), Eigen::Vector3d::Zero()) {}

}  // namespace kingen::rt
