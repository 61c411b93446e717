// Closure constraints of closed kinematic loops, numerically: Φ(q), the constraint Jacobian Φ_q, the
// velocity product Φ̇_q q̇ and the mobility dof − rank Φ_q, from forward kinematics and the runtime's Jacobians.
#pragma once

#include "kingen/rt/data.hpp"
#include "kingen/rt/jacobian.hpp"
#include "kingen/rt/model.hpp"

#include <Eigen/Core>

namespace kingen::rt {

// The rows, per Loop (model.hpp) with r = p_a − p_b, R_in the rotation of frame `expressed_in`, R_a, R_b the
// endpoint frames' rotations, all in world coordinates, and [v; ω] = J q̇ the world twists (jacobian.hpp):
//
// Position rows φ = R_inᵀ r. Since Ṙ_in = S(ω_in) R_in, d/dt R_inᵀ = −R_inᵀ S(ω_in), so
//     φ̇ = R_inᵀ (ṙ − ω_in × r) = R_inᵀ (v_a − v_b + S(r) ω_in),   Φ_q = R_inᵀ (J_v,a − J_v,b + S(r) J_ω,in).
// Differentiating u = ṙ − ω_in × r once more at q̈ = 0, with [a; α] = J̇ q̇ (jacobian_derivative.hpp):
//     Φ̇_q q̇ = R_inᵀ (u̇ − ω_in × u) = R_inᵀ (a_a − a_b − α_in × r − 2 ω_in × ṙ + ω_in × (ω_in × r)).
//
// Orientation rows φ = v, the vector part of the unit quaternion (w, v) of R_rel = R_bᵀ R_a with w ≥ 0.
// Ṙ_rel = R_bᵀ S(ω_a − ω_b) R_a = S(ω_rel) R_rel with ω_rel = R_bᵀ (ω_a − ω_b): the relative angular
// velocity in b's coordinates, acting from the left. For Ṙ = S(ω) R the quaternion obeys q̇ = ½ (0, ω) ⊗ q
// (Hamilton product), that is ẇ = −½ vᵀ ω_rel and
//     φ̇ = v̇ = ½ (w E − S(v)) ω_rel,   Φ_q = ½ (w E − S(v)) R_bᵀ (J_ω,a − J_ω,b).
// (In a's coordinates, ω' = R_relᵀ ω_rel, the same rate is ½ (w E + S(v)) ω'; the tests check the sign
// against finite differences of Φ.) At q̈ = 0, with ω̇_rel = R_bᵀ (α_a − α_b − ω_b × (ω_a − ω_b)):
//     Φ̇_q q̇ = ½ (ẇ ω_rel − v̇ × ω_rel) + ½ (w E − S(v)) ω̇_rel.
// At w = 0 (a relative rotation by π) Φ jumps between v and −v; near closure w ≈ 1.
//
// Rows appear loop by loop in Model::loops order, and within a loop in the order of Loop::components.

// The number of rows of Φ: the total of the loops' components.
int constraint_count(const Model& model);

// Throws std::invalid_argument naming the first bad loop: an endpoint, `expressed_in` or a component out
// of range, a component listed twice, or an orientation row whose endpoints are not both frames.
// (Model::validate checks the tree; the checked entry points below call both.)
void validate_loops(const Model& model);

// Workspace for the hot paths: the kinematics Data and three 6 × dof Jacobians, sized once.
struct LoopData {
    explicit LoopData(const Model& model);

    Data data;
    Jacobian J_a, J_b, J_in;
};

// Hot paths: no allocation, no exceptions. q (and q̇) have model.dof() entries; phi / gamma have
// constraint_count(model) rows and Phi_q constraint_count(model) × dof; the model (with validate_loops)
// and the workspace built from it are only asserted. Afterwards work.data holds the poses at q.
void constraints(const Model& model, LoopData& work, const Eigen::Ref<const Eigen::VectorXd>& q,
                 Eigen::Ref<Eigen::VectorXd> phi);
void constraint_jacobian(const Model& model, LoopData& work, const Eigen::Ref<const Eigen::VectorXd>& q,
                         Eigen::Ref<Eigen::MatrixXd> Phi_q);
// Φ and Φ_q from the same kinematics.
void constraints_and_jacobian(const Model& model, LoopData& work, const Eigen::Ref<const Eigen::VectorXd>& q,
                              Eigen::Ref<Eigen::VectorXd> phi, Eigen::Ref<Eigen::MatrixXd> Phi_q);
// γ = Φ̇_q q̇, so that Φ̈ = Φ_q q̈ + γ (the acceleration constraint is Φ_q q̈ = −γ).
void constraint_jacobian_dot_qdot(const Model& model, LoopData& work, const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& qdot, Eigen::Ref<Eigen::VectorXd> gamma);

// One-off checked evaluations (they allocate): throw std::invalid_argument if the model or its loops are
// invalid or a joint vector has the wrong size.
Eigen::VectorXd constraints(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q);
Eigen::MatrixXd constraint_jacobian(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q);
Eigen::VectorXd constraint_jacobian_dot_qdot(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                                             const Eigen::Ref<const Eigen::VectorXd>& qdot);

// The mobility dof − rank Φ_q at q (the instantaneous degrees of freedom; meaningful at an assembled q),
// with singularity.hpp's rank and its default tolerance, or the given one. dof when there are no loops.
int mobility(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q);
int mobility(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, double tolerance);

}  // namespace kingen::rt
