// Assembly of closed loops: solving Φ(q) = 0 for the dependent joints given the independent ones (damped
// Newton, Levenberg–Marquardt style), the dependent joint rates, and Jacobians w.r.t. the independent joints.
#pragma once

#include "kingen/rt/loop_constraints.hpp"
#include "kingen/rt/model.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SVD>

#include <limits>
#include <vector>

namespace kingen::rt {

struct AssemblyOptions {
    // Damped steps tried, accepted or rejected (each one evaluation of Φ).
    int max_iterations = 100;
    // Converged when ‖Φ(q)‖∞ ≤ tolerance. Must exceed the rounding level of Φ (≈ 1e-16 × the mechanism's
    // size), else the solver stalls there and reports singular.
    double tolerance = 1e-12;
    // The first damping μ relative to the largest diagonal entry of AᵀA (A = Φ_q's dependent columns);
    // then μ follows the gain ratio of actual to predicted decrease (Nielsen's update).
    double initial_damping = 1e-3;
    // Steps are shortened to at most this in every joint (rad or m), so that a start near a singular
    // configuration cannot throw the joints several turns away.
    double max_step = 1.0;
    // Stationary point with Φ ≠ 0 (no dependent joint motion reduces Φ to first order, e.g. a loop that
    // cannot close): max_j |a_jᵀ Φ| / (‖a_j‖ ‖Φ‖) ≤ gradient_tolerance over A's columns a_j. Near such a
    // minimum ‖Φ‖ changes with the square of the distance, so rounding hides cosines below ~1e-8.
    double gradient_tolerance = 1e-6;
    // A dependent joint beyond ±divergence_bound (rad or m) counts as diverged.
    double divergence_bound = 1e6;
};

enum class AssemblyStatus {
    converged,        // ‖Φ(q)‖∞ ≤ tolerance
    iteration_limit,  // max_iterations steps tried without converging
    singular,         // stalled with Φ ≠ 0: a stationary point of ‖Φ‖ (or a step below rounding)
    diverged,         // a non-finite Φ or Φ_q (e.g. a non-finite start) or a joint beyond divergence_bound
};

const char* to_string(AssemblyStatus status);

struct AssemblyResult {
    AssemblyStatus status = AssemblyStatus::diverged;
    int iterations = 0;  // damped steps tried
    double residual = std::numeric_limits<double>::infinity();  // ‖Φ(q)‖∞ at q
    // dof entries. Converged: the assembled configuration. Otherwise the iterate with the smallest residual
    // (steps are only accepted when they reduce ‖Φ‖₂), which is finite unless the start was not.
    // The independent entries are always the start's, bit for bit.
    Eigen::VectorXd q;

    bool converged() const { return status == AssemblyStatus::converged; }
};

// The partition of the joints and every buffer the solver and the projections use, sized once: calls
// with a workspace built from the model allocate nothing.
struct AssemblyWorkspace {
    // Independent joints from model.independent. Throws std::invalid_argument if the model or its
    // loops are invalid (Model::validate, validate_loops) or an independent index is out of range or repeated.
    explicit AssemblyWorkspace(const Model& model);
    // An explicit list of independent joint indices instead (may be empty: every joint is dependent).
    AssemblyWorkspace(const Model& model, std::vector<int> independent);

    std::vector<int> independent;  // as given
    std::vector<int> dependent;    // the other joints, in increasing order

    // Buffers (m = constraint_count, k = dependent count, n = independent count).
    LoopData loop;
    Eigen::VectorXd phi, phi_trial;           // m
    Eigen::MatrixXd Phi_q;                    // m × dof
    Eigen::MatrixXd A;                        // m × k: Φ_q's dependent columns
    Eigen::MatrixXd normal, damped;           // k × k: AᵀA and AᵀA + μ E
    Eigen::VectorXd gradient, step;           // k
    Eigen::VectorXd q_trial;                  // dof
    Eigen::LLT<Eigen::MatrixXd> llt;          // of damped
    Eigen::JacobiSVD<Eigen::MatrixXd> svd;    // of Φ_dep when square
    Eigen::MatrixXd Phi_ind, scaled;          // m × n: Φ_ind, then Σ⁻¹ Uᵀ Φ_ind
    Eigen::MatrixXd G;                        // dof × n: velocity_map
    Jacobian J;                               // 6 × dof
    AssemblyResult result;
};

// Hot path: solves Φ(q) = 0 for the dependent joints from q_start (dof entries: the independent joints'
// values and a first guess of the dependent ones). No exception, no allocation; the model and the
// workspace built from it are only asserted. The result lives in work.result until the next call.
const AssemblyResult& assemble(const Model& model, AssemblyWorkspace& work,
                               const Eigen::Ref<const Eigen::VectorXd>& q_start, const AssemblyOptions& options = {});

// Checked one-off (allocates): throws std::invalid_argument for an invalid model or a q_start of the wrong size.
AssemblyResult assemble(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q_start,
                        const AssemblyOptions& options = {});

// Velocities of an assembled configuration. They need a square partition (as many constraint rows as
// dependent joints) whose block Φ_dep is well conditioned: σ_min / σ_max ≥ min_inverse_condition.
// Otherwise they report it and fill their output with NaN, so that ignoring the status shows.
enum class ProjectionStatus {
    ok,
    not_square,  // constraint_count(model) != number of dependent joints
    singular,    // Φ_dep is singular or ill-conditioned at q (also for non-finite entries)
};

const char* to_string(ProjectionStatus status);

constexpr double default_min_inverse_condition = 1e-12;

// G = ∂q/∂q_ind (dof × independent count), q̇ = G q̇_ind: the rows of independent joints are the unit
// rows, those of dependent joints −Φ_dep⁻¹ Φ_ind. Hot path: no allocation, no exception.
ProjectionStatus velocity_map(const Model& model, AssemblyWorkspace& work, const Eigen::Ref<const Eigen::VectorXd>& q,
                              Eigen::Ref<Eigen::MatrixXd> G,
                              double min_inverse_condition = default_min_inverse_condition);

// q̇_dep = −Φ_dep⁻¹ Φ_ind q̇_ind: on entry qdot (dof entries) holds the independent joints' rates; the
// dependent entries are overwritten. Hot path.
ProjectionStatus dependent_velocities(const Model& model, AssemblyWorkspace& work,
                                      const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> qdot,
                                      double min_inverse_condition = default_min_inverse_condition);

// The geometric Jacobian (world coordinates, jacobian.hpp) of a frame or a point w.r.t. the independent
// joints only: J_ind + J_dep (−Φ_dep⁻¹ Φ_ind) = J G, 6 × independent count. Hot path.
ProjectionStatus independent_frame_jacobian(const Model& model, AssemblyWorkspace& work,
                                            const Eigen::Ref<const Eigen::VectorXd>& q, int frame,
                                            Eigen::Ref<Eigen::MatrixXd> J_independent,
                                            double min_inverse_condition = default_min_inverse_condition);
ProjectionStatus independent_point_jacobian(const Model& model, AssemblyWorkspace& work,
                                            const Eigen::Ref<const Eigen::VectorXd>& q, int point,
                                            Eigen::Ref<Eigen::MatrixXd> J_independent,
                                            double min_inverse_condition = default_min_inverse_condition);

}  // namespace kingen::rt
