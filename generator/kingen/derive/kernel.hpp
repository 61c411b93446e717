// Kernels: one straight-line program per generated function (pose of a frame, position of a point).
#pragma once

#include "kingen/derive/program.hpp"
#include "kingen/model/model.hpp"

#include <string>
#include <vector>

namespace kingen::derive {

struct Kernel {
    enum class Kind { pose, position };
    Kind kind = Kind::pose;
    std::string target;              // frame or point name
    int rows = 0, cols = 0;
    std::vector<Step> steps;
    std::vector<GiNaC::ex> outputs;  // rows·cols entries, row-major; each a constant or an operand

    std::string function_name() const { return (kind == Kind::pose ? "pose_" : "position_") + target; }
};

std::vector<GiNaC::symbol> joint_symbols(const model::Model& model);

Kernel pose_kernel(const model::Model& model, int frame);   // H_world^frame, 4×4
Kernel position_kernel(const model::Model& model, int point);  // p_world, 3×1
// Every frame but world, then every point, in model order.
std::vector<Kernel> all_kernels(const model::Model& model);

// The motions from the root to `frame`, and for a point, on to the point.
std::vector<model::Motion> motions_to_frame(const model::Model& model, int frame);
std::vector<model::Motion> motions_to_point(const model::Model& model, int point);

}  // namespace kingen::derive
