// Closure constraints row by row from the endpoints' poses, world Jacobians and bias accelerations.
#include "kingen/rt/loop_constraints.hpp"

#include "checks.hpp"
#include "kingen/rt/forward_kinematics.hpp"
#include "kingen/rt/homogeneous.hpp"  // skew
#include "kingen/rt/jacobian_derivative.hpp"
#include "kingen/rt/singularity.hpp"

#include <Eigen/Geometry>  // cross, Quaterniond

#include <cassert>
#include <stdexcept>
#include <string>

namespace kingen::rt {

namespace {

bool is_position(int component) { return component < 3; }

// The frame whose rotation an endpoint carries: the frame itself, or the point's frame.
int frame_of(const Model& model, const Loop::Endpoint& end) {
    return end.kind == Loop::End::frame ? end.index : model.points[end.index].frame;
}

Eigen::Vector3d position_of(const Data& data, const Loop::Endpoint& end) {
    return end.kind == Loop::End::frame ? Eigen::Vector3d(data.poses[end.index].topRightCorner<3, 1>())
                                        : data.positions[end.index];
}

void jacobian_of(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q, const Loop::Endpoint& end,
                 Eigen::Ref<Jacobian> J) {
    if (end.kind == Loop::End::frame)
        frame_jacobian(model, data, q, end.index, J);
    else
        point_jacobian(model, data, q, end.index, J);
}

Vector6d bias_of(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& qdot, const Loop::Endpoint& end) {
    return end.kind == Loop::End::frame ? frame_jacobian_dot_qdot(model, q, qdot, end.index)
                                        : point_jacobian_dot_qdot(model, q, qdot, end.index);
}

bool has_position_rows(const Loop& loop) {
    for (const int c : loop.components)
        if (is_position(c)) return true;
    return false;
}
bool has_orientation_rows(const Loop& loop) {
    for (const int c : loop.components)
        if (!is_position(c)) return true;
    return false;
}

// The loop's geometry at the poses in data: r = p_a − p_b, R_in, R_b and the quaternion (w, v) of R_bᵀ R_a.
struct Geometry {
    Eigen::Vector3d r;
    Eigen::Matrix3d R_in, R_b;
    double w = 1.0;
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
};

Geometry geometry(const Model& model, const Data& data, const Loop& loop) {
    Geometry g;
    g.r = position_of(data, loop.a) - position_of(data, loop.b);
    g.R_in = data.poses[loop.expressed_in].topLeftCorner<3, 3>();
    g.R_b = data.poses[frame_of(model, loop.b)].topLeftCorner<3, 3>();
    if (has_orientation_rows(loop)) {
        const Eigen::Matrix3d R_a = data.poses[frame_of(model, loop.a)].topLeftCorner<3, 3>();
        const Eigen::Matrix3d R_rel = g.R_b.transpose() * R_a;
        // Eigen's conversion takes the largest of w², x², y², z² by a square root (as Shepperd's method).
        Eigen::Quaterniond quaternion(R_rel);
        quaternion.normalize();
        const double sign = quaternion.w() < 0 ? -1.0 : 1.0;
        g.w = sign * quaternion.w();
        g.v = sign * quaternion.vec();
    }
    return g;
}

// ½ (w E − S(v)): maps ω_rel (b's coordinates) to v̇.
Eigen::Matrix3d rate_map(const Geometry& g) {
    return 0.5 * (g.w * Eigen::Matrix3d::Identity() - skew(g.v));
}

void write_rows(const Loop& loop, const Eigen::Vector3d& position, const Eigen::Vector3d& orientation, Eigen::Index row,
                Eigen::Ref<Eigen::VectorXd> out) {
    for (const int c : loop.components) out[row++] = is_position(c) ? position[c] : orientation[c - 3];
}

// Φ_q rows of one loop from the three Jacobians in work (J_in only read when the loop has position rows
// and expressed_in is not the world).
void jacobian_rows(const Loop& loop, const Geometry& g, const LoopData& work, Eigen::Index row,
                   Eigen::Ref<Eigen::MatrixXd> Phi_q) {
    const Eigen::Matrix3d R_in_t = g.R_in.transpose(), S_r = skew(g.r);
    const Eigen::Matrix3d orientation_map = rate_map(g) * g.R_b.transpose();
    const bool moving_in = loop.expressed_in != 0;
    for (Eigen::Index j = 0; j < Phi_q.cols(); ++j) {
        Eigen::Vector3d position = Eigen::Vector3d::Zero(), orientation = Eigen::Vector3d::Zero();
        if (has_position_rows(loop)) {
            Eigen::Vector3d v = work.J_a.col(j).head<3>() - work.J_b.col(j).head<3>();
            if (moving_in) v += S_r * work.J_in.col(j).tail<3>();
            position = R_in_t * v;
        }
        if (has_orientation_rows(loop))
            orientation = orientation_map * (work.J_a.col(j).tail<3>() - work.J_b.col(j).tail<3>());
        Eigen::Index r = row;
        for (const int c : loop.components) Phi_q(r++, j) = is_position(c) ? position[c] : orientation[c - 3];
    }
}

// Fills J_a, J_b (and J_in when needed) at q; afterwards data holds the poses at q.
void loop_jacobians(const Model& model, LoopData& work, const Eigen::Ref<const Eigen::VectorXd>& q, const Loop& loop) {
    if (loop.expressed_in != 0 && has_position_rows(loop))
        frame_jacobian(model, work.data, q, loop.expressed_in, work.J_in);
    jacobian_of(model, work.data, q, loop.b, work.J_b);
    jacobian_of(model, work.data, q, loop.a, work.J_a);
}

[[noreturn]] void invalid_loop(std::size_t index, const Loop& loop, const std::string& what) {
    throw std::invalid_argument("kingen::rt::Model: loop " + std::to_string(index) + " ('" + loop.name + "') " +
                                what);
}

void check_endpoint(std::size_t index, const Loop& loop, const Model& model, const Loop::Endpoint& end,
                    const char* which) {
    const std::size_t count = end.kind == Loop::End::frame ? model.frames.size() : model.points.size();
    if (end.index < 0 || static_cast<std::size_t>(end.index) >= count)
        invalid_loop(index, loop,
                     std::string("has endpoint ") + which + " " +
                         (end.kind == Loop::End::frame ? "frame " : "point ") + std::to_string(end.index) +
                         ", which does not exist");
}

}  // namespace

int constraint_count(const Model& model) {
    int count = 0;
    for (const Loop& loop : model.loops) count += static_cast<int>(loop.components.size());
    return count;
}

void validate_loops(const Model& model) {
    for (std::size_t l = 0; l < model.loops.size(); ++l) {
        const Loop& loop = model.loops[l];
        check_endpoint(l, loop, model, loop.a, "a");
        check_endpoint(l, loop, model, loop.b, "b");
        if (loop.expressed_in < 0 || static_cast<std::size_t>(loop.expressed_in) >= model.frames.size())
            invalid_loop(l, loop, "is expressed in frame " + std::to_string(loop.expressed_in) +
                                      ", which does not exist");
        bool seen[6] = {false, false, false, false, false, false};
        for (const int c : loop.components) {
            if (c < 0 || c > 5) invalid_loop(l, loop, "has component " + std::to_string(c) + " outside [0, 6)");
            if (seen[c]) invalid_loop(l, loop, "lists component " + std::to_string(c) + " twice");
            seen[c] = true;
            if (!is_position(c) && (loop.a.kind != Loop::End::frame || loop.b.kind != Loop::End::frame))
                invalid_loop(l, loop, "constrains orientation (component " + std::to_string(c) +
                                          ") but an endpoint is a point");
        }
    }
}

LoopData::LoopData(const Model& model)
    : data(model), J_a(6, model.dof()), J_b(6, model.dof()), J_in(6, model.dof()) {}

void constraints(const Model& model, LoopData& work, const Eigen::Ref<const Eigen::VectorXd>& q,
                 Eigen::Ref<Eigen::VectorXd> phi) {
    assert(q.size() == model.dof() && phi.size() == constraint_count(model));
    forward_kinematics(model, work.data, q);
    Eigen::Index row = 0;
    for (const Loop& loop : model.loops) {
        const Geometry g = geometry(model, work.data, loop);
        write_rows(loop, g.R_in.transpose() * g.r, g.v, row, phi);
        row += static_cast<Eigen::Index>(loop.components.size());
    }
}

void constraint_jacobian(const Model& model, LoopData& work, const Eigen::Ref<const Eigen::VectorXd>& q,
                         Eigen::Ref<Eigen::MatrixXd> Phi_q) {
    assert(q.size() == model.dof() && Phi_q.rows() == constraint_count(model) && Phi_q.cols() == model.dof());
    Eigen::Index row = 0;
    for (const Loop& loop : model.loops) {
        loop_jacobians(model, work, q, loop);
        jacobian_rows(loop, geometry(model, work.data, loop), work, row, Phi_q);
        row += static_cast<Eigen::Index>(loop.components.size());
    }
}

void constraints_and_jacobian(const Model& model, LoopData& work, const Eigen::Ref<const Eigen::VectorXd>& q,
                              Eigen::Ref<Eigen::VectorXd> phi, Eigen::Ref<Eigen::MatrixXd> Phi_q) {
    assert(q.size() == model.dof() && phi.size() == constraint_count(model));
    assert(Phi_q.rows() == constraint_count(model) && Phi_q.cols() == model.dof());
    Eigen::Index row = 0;
    for (const Loop& loop : model.loops) {
        loop_jacobians(model, work, q, loop);  // every frame_jacobian runs forward_kinematics at q first
        const Geometry g = geometry(model, work.data, loop);
        write_rows(loop, g.R_in.transpose() * g.r, g.v, row, phi);
        jacobian_rows(loop, g, work, row, Phi_q);
        row += static_cast<Eigen::Index>(loop.components.size());
    }
}

void constraint_jacobian_dot_qdot(const Model& model, LoopData& work, const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& qdot, Eigen::Ref<Eigen::VectorXd> gamma) {
    assert(q.size() == model.dof() && qdot.size() == model.dof() && gamma.size() == constraint_count(model));
    Eigen::Index row = 0;
    for (const Loop& loop : model.loops) {
        loop_jacobians(model, work, q, loop);
        const Geometry g = geometry(model, work.data, loop);
        // Twists and bias accelerations of the endpoints (and of expressed_in) in world coordinates.
        const Vector6d twist_a = work.J_a * qdot, twist_b = work.J_b * qdot;
        const Vector6d bias_a = bias_of(model, q, qdot, loop.a), bias_b = bias_of(model, q, qdot, loop.b);
        Eigen::Vector3d position = Eigen::Vector3d::Zero(), orientation = Eigen::Vector3d::Zero();
        if (has_position_rows(loop)) {
            const Eigen::Vector3d r_dot = twist_a.head<3>() - twist_b.head<3>();
            Eigen::Vector3d u_dot = bias_a.head<3>() - bias_b.head<3>();
            if (loop.expressed_in != 0) {
                const Eigen::Vector3d omega = work.J_in.bottomRows<3>() * qdot;
                const Eigen::Vector3d alpha = frame_jacobian_dot_qdot(model, q, qdot, loop.expressed_in).tail<3>();
                u_dot += -alpha.cross(g.r) - 2.0 * omega.cross(r_dot) + omega.cross(omega.cross(g.r));
            }
            position = g.R_in.transpose() * u_dot;
        }
        if (has_orientation_rows(loop)) {
            const Eigen::Vector3d omega_b = twist_b.tail<3>(), delta = twist_a.tail<3>() - twist_b.tail<3>();
            const Eigen::Vector3d omega_rel = g.R_b.transpose() * delta;
            const Eigen::Vector3d omega_rel_dot =
                g.R_b.transpose() * (bias_a.tail<3>() - bias_b.tail<3>() - omega_b.cross(delta));
            const double w_dot = -0.5 * g.v.dot(omega_rel);
            const Eigen::Vector3d v_dot = rate_map(g) * omega_rel;
            orientation = 0.5 * (w_dot * omega_rel - v_dot.cross(omega_rel)) + rate_map(g) * omega_rel_dot;
        }
        write_rows(loop, position, orientation, row, gamma);
        row += static_cast<Eigen::Index>(loop.components.size());
    }
}

namespace {

void check_model(const Model& model) {
    model.validate();
    validate_loops(model);
}

}  // namespace

Eigen::VectorXd constraints(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
    check_model(model);
    detail::check_joint_vector("constraints", "q", q.size(), model);
    LoopData work(model);
    Eigen::VectorXd phi(constraint_count(model));
    constraints(model, work, q, phi);
    return phi;
}

Eigen::MatrixXd constraint_jacobian(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
    check_model(model);
    detail::check_joint_vector("constraint_jacobian", "q", q.size(), model);
    LoopData work(model);
    Eigen::MatrixXd Phi_q(constraint_count(model), model.dof());
    constraint_jacobian(model, work, q, Phi_q);
    return Phi_q;
}

Eigen::VectorXd constraint_jacobian_dot_qdot(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                                             const Eigen::Ref<const Eigen::VectorXd>& qdot) {
    check_model(model);
    detail::check_joint_vector("constraint_jacobian_dot_qdot", "q", q.size(), model);
    detail::check_joint_vector("constraint_jacobian_dot_qdot", "qdot", qdot.size(), model);
    LoopData work(model);
    Eigen::VectorXd gamma(constraint_count(model));
    constraint_jacobian_dot_qdot(model, work, q, qdot, gamma);
    return gamma;
}

int mobility(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
    const Eigen::MatrixXd Phi_q = constraint_jacobian(model, q);
    return Phi_q.rows() == 0 ? model.dof() : model.dof() - rank(Phi_q);
}

int mobility(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, double tolerance) {
    const Eigen::MatrixXd Phi_q = constraint_jacobian(model, q);
    return Phi_q.rows() == 0 ? model.dof() : model.dof() - rank(Phi_q, tolerance);
}

}  // namespace kingen::rt
