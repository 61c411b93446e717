// Constant description of a kinematic tree for numeric evaluation (the runtime's "Model").
#pragma once

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace kingen::rt {

// amount = constant + sum_k coefficient_k * q[joint_k]: how joints enter one elementary motion.
struct Affine {
    double constant = 0.0;
    std::vector<std::pair<int, double>> terms;  // (joint index, coefficient)

    double operator()(const Eigen::Ref<const Eigen::VectorXd>& q) const;
    // d amount / dt = sum_k coefficient_k * qdot[joint_k]: the constant drops out.
    double rate(const Eigen::Ref<const Eigen::VectorXd>& qdot) const;
};

// One elementary motion, applied about/along the current (moving) axes.
struct Motion {
    enum class Kind { rotation, translation };
    Kind kind = Kind::rotation;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit vector in the frame before the motion
    Affine amount;                                    // angle [rad] or distance
};

// A frame: its pose is the parent's pose times the product of its motions, left to right.
struct Frame {
    std::string name;
    int parent = -1;  // index into Model::frames; -1 only for the root "world"
    std::vector<Motion> motions;
};

// A point fixed in a frame, in that frame's coordinates.
struct Point {
    std::string name;
    int frame = 0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

// A closure constraint of a closed kinematic loop: Φ = 0 when the loop is closed. Its position rows are
// R_in^T (p_a − p_b), the difference of two points (a frame origin or a Model point each) expressed in frame
// `expressed_in` (0: world). Its orientation rows (frame to frame only) are the vector part of the quaternion
// of R_b^T R_a with w ≥ 0, that is sin(θ/2)·u: zero exactly when the frames are aligned, Jacobian ½·I there.
struct Loop {
    enum class End { frame, point };
    struct Endpoint {
        End kind = End::frame;
        int index = 0;  // into Model::frames or Model::points
    };
    std::string name;
    Endpoint a, b;
    int expressed_in = 0;
    std::vector<int> components;  // 0, 1, 2 = x, y, z position rows; 3, 4, 5 = rx, ry, rz orientation rows
};

struct Model {
    std::vector<std::string> joint_names;  // generalized coordinates, in order
    std::vector<Frame> frames;             // frames[0] is "world"; every parent precedes its children
    std::vector<Point> points;
    std::vector<Loop> loops;        // closure constraints; Φ stacks their rows in order
    std::vector<int> independent;   // joints chosen as independent (actuated), or empty

    int dof() const { return static_cast<int>(joint_names.size()); }
    // Index of the named frame / point, or -1.
    int frame_index(std::string_view name) const;
    int point_index(std::string_view name) const;
    // Throws std::invalid_argument naming the first violation of the invariants stated above
    // (evaluation only asserts them).
    void validate() const;
};

}  // namespace kingen::rt
