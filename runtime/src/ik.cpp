// FrameKernel: the runtime's forward kinematics and frame Jacobian as a kernel for the IK solvers.
#include "kingen/rt/ik.hpp"

#include "checks.hpp"
#include "kingen/rt/forward_kinematics.hpp"

#include <cassert>

namespace kingen::rt {

FrameKernel::FrameKernel(const Model& model, int frame) : model_(&model), data_((model.validate(), model)), frame_(frame) {
    detail::check_frame("FrameKernel", frame, model);
}

void FrameKernel::operator()(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Matrix4d& H, Eigen::Ref<Jacobian> J) {
    assert(q.size() == model_->dof() && J.cols() == model_->dof());
    frame_jacobian(*model_, data_, q, frame_, J);  // evaluates forward_kinematics into data_ first
    H = data_.poses[frame_];
}

}  // namespace kingen::rt
