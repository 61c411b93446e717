// Assembly by Levenberg–Marquardt on Φ_q's dependent columns; projections through an SVD of Φ_dep.
#include "kingen/rt/assembly.hpp"

#include "checks.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace kingen::rt {

namespace {

constexpr double epsilon = std::numeric_limits<double>::epsilon();
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

std::vector<int> checked_independent(const Model& model, std::vector<int> independent) {
    model.validate();
    validate_loops(model);
    std::vector<bool> seen(static_cast<std::size_t>(model.dof()), false);
    for (const int j : independent) {
        if (j < 0 || j >= model.dof())
            throw std::invalid_argument("kingen::rt::AssemblyWorkspace: independent joint index " + std::to_string(j) +
                                        " is outside [0, " + std::to_string(model.dof()) + ")");
        if (seen[static_cast<std::size_t>(j)])
            throw std::invalid_argument("kingen::rt::AssemblyWorkspace: independent joint " + std::to_string(j) +
                                        " ('" + model.joint_names[static_cast<std::size_t>(j)] + "') is listed twice");
        seen[static_cast<std::size_t>(j)] = true;
    }
    return independent;
}

std::vector<int> complement(int dof, const std::vector<int>& independent) {
    std::vector<int> dependent;
    for (int j = 0; j < dof; ++j)
        if (std::find(independent.begin(), independent.end(), j) == independent.end()) dependent.push_back(j);
    return dependent;
}

double max_abs(const Eigen::VectorXd& v) { return v.size() == 0 ? 0.0 : v.cwiseAbs().maxCoeff(); }

double max_abs_dependent(const Eigen::VectorXd& q, const std::vector<int>& dependent) {
    double m = 0.0;
    for (const int j : dependent) m = std::max(m, std::abs(q[j]));
    return m;
}

// The largest cosine between Φ and a column of A; 0 when every column vanishes.
double largest_cosine(const Eigen::MatrixXd& A, const Eigen::VectorXd& gradient, double phi_norm) {
    double largest = 0.0;
    for (Eigen::Index c = 0; c < A.cols(); ++c) {
        const double column_norm = A.col(c).norm();
        if (column_norm > 0.0) largest = std::max(largest, std::abs(gradient[c]) / (column_norm * phi_norm));
    }
    return largest;
}

// xᵀ M x without a temporary.
double quadratic_form(const Eigen::MatrixXd& M, const Eigen::VectorXd& x) {
    double sum = 0.0;
    for (Eigen::Index j = 0; j < M.cols(); ++j) sum += x[j] * M.col(j).dot(x);
    return sum;
}

void gather_columns(const Eigen::MatrixXd& from, const std::vector<int>& columns, Eigen::MatrixXd& to) {
    for (std::size_t c = 0; c < columns.size(); ++c) to.col(static_cast<Eigen::Index>(c)) = from.col(columns[c]);
}

AssemblyResult& finish(AssemblyResult& result, AssemblyStatus status) {
    result.status = status;
    return result;
}

// work.G from Φ_q at q; the status of Φ_dep.
ProjectionStatus compute_velocity_map(const Model& model, AssemblyWorkspace& work,
                                      const Eigen::Ref<const Eigen::VectorXd>& q, double min_inverse_condition) {
    const Eigen::Index k = static_cast<Eigen::Index>(work.dependent.size());
    if (work.Phi_q.rows() != k) {
        work.G.setConstant(not_a_number);
        return ProjectionStatus::not_square;
    }
    work.G.setZero();
    for (std::size_t i = 0; i < work.independent.size(); ++i)
        work.G(work.independent[i], static_cast<Eigen::Index>(i)) = 1.0;
    if (k == 0) return ProjectionStatus::ok;
    constraint_jacobian(model, work.loop, q, work.Phi_q);
    if (!work.Phi_q.allFinite()) {
        work.G.setConstant(not_a_number);
        return ProjectionStatus::singular;
    }
    gather_columns(work.Phi_q, work.dependent, work.A);
    gather_columns(work.Phi_q, work.independent, work.Phi_ind);
    work.svd.compute(work.A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::VectorXd& sigma = work.svd.singularValues();  // largest first
    if (!(sigma[0] > 0.0) || !(sigma[k - 1] >= min_inverse_condition * sigma[0])) {
        work.G.setConstant(not_a_number);
        return ProjectionStatus::singular;
    }
    // Φ_dep⁻¹ = V Σ⁻¹ Uᵀ.
    work.scaled.noalias() = work.svd.matrixU().transpose() * work.Phi_ind;
    for (Eigen::Index i = 0; i < k; ++i) work.scaled.row(i) /= sigma[i];
    for (Eigen::Index c = 0; c < k; ++c)
        work.G.row(work.dependent[static_cast<std::size_t>(c)]).noalias() =
            -work.svd.matrixV().row(c) * work.scaled;
    return ProjectionStatus::ok;
}

// q = q_start, with Φ and Φ_q there; diverged for a non-finite start or Φ.
std::optional<AssemblyStatus> start(const Model& model, AssemblyWorkspace& work,
                                    const Eigen::Ref<const Eigen::VectorXd>& q_start) {
    AssemblyResult& result = work.result;
    result.q = q_start;
    result.iterations = 0;
    result.residual = std::numeric_limits<double>::infinity();
    if (!result.q.allFinite()) return AssemblyStatus::diverged;
    constraints_and_jacobian(model, work.loop, result.q, work.phi, work.Phi_q);
    result.residual = max_abs(work.phi);
    if (!std::isfinite(result.residual)) return AssemblyStatus::diverged;
    return std::nullopt;
}

// The status at q if the solve ends there, before a step.
std::optional<AssemblyStatus> status_at(const AssemblyWorkspace& work, const AssemblyOptions& options) {
    if (work.result.residual <= options.tolerance) return AssemblyStatus::converged;
    if (work.dependent.empty()) return AssemblyStatus::singular;  // nothing to move
    if (!work.Phi_q.allFinite()) return AssemblyStatus::diverged;
    return std::nullopt;
}

// work.A and the gradient Aᵀ Φ at q; whether q is a stationary point of ‖Φ‖ (Φ ≠ 0): no column of A
// reduces it to first order.
bool stationary(AssemblyWorkspace& work, const AssemblyOptions& options, double phi_squared) {
    gather_columns(work.Phi_q, work.dependent, work.A);
    work.gradient.noalias() = work.A.transpose() * work.phi;
    return largest_cosine(work.A, work.gradient, std::sqrt(phi_squared)) <= options.gradient_tolerance;
}

// Damping μ and its growth factor ν after a rejected step (Nielsen's update, Madsen, Nielsen and
// Tingleff, "Methods for non-linear least squares problems", 2004, section 3.2).
struct Damping {
    double mu = -1.0;  // < 0 until scaled to the first AᵀA
    double nu = 2.0;
    double floor = 0.0;
};

// μ relative to the largest diagonal entry of the first AᵀA.
void scale_damping(Damping& damping, const Eigen::MatrixXd& normal, double initial_damping) {
    if (!(damping.mu < 0.0)) return;
    const double scale = std::max(normal.diagonal().maxCoeff(), std::numeric_limits<double>::min());
    damping.mu = initial_damping * scale;
    damping.floor = epsilon * epsilon * scale;
}

void increase_damping(Damping& damping) {
    damping.mu *= damping.nu;
    damping.nu *= 2.0;
}

// After an accepted step with gain ratio rho (actual over predicted decrease).
void decrease_damping(Damping& damping, double rho) {
    const double t = 2.0 * rho - 1.0;
    damping.mu = std::max(damping.mu * std::max(1.0 / 3.0, 1.0 - t * t * t), damping.floor);
    damping.nu = 2.0;
}

// work.step minimising ‖Φ + A step‖² + μ ‖step‖²; false if it cannot be computed (only for a huge
// ill-conditioned AᵀA with a tiny μ).
bool damped_step(AssemblyWorkspace& work, double mu) {
    work.damped = work.normal;
    work.damped.diagonal().array() += mu;
    work.llt.compute(work.damped);
    if (work.llt.info() != Eigen::Success) return false;
    work.step = work.llt.solve(work.gradient);
    work.step = -work.step;
    return work.step.allFinite();
}

// Φ at q_trial = q + step (in the dependent joints); q_trial becomes q if it reduces ‖Φ‖₂, and the
// damping follows. Whether it did.
bool try_step(const Model& model, AssemblyWorkspace& work, Damping& damping, double phi_squared) {
    // The decrease of ½‖Φ‖² that the linear model ½‖Φ + A step‖² predicts (> 0 for a descent step).
    const double predicted = -work.step.dot(work.gradient) - 0.5 * quadratic_form(work.normal, work.step);
    work.q_trial = work.result.q;
    for (Eigen::Index c = 0; c < work.step.size(); ++c)
        work.q_trial[work.dependent[static_cast<std::size_t>(c)]] += work.step[c];
    constraints(model, work.loop, work.q_trial, work.phi_trial);
    const double trial_squared = work.phi_trial.squaredNorm();
    if (!(std::isfinite(trial_squared) && trial_squared < phi_squared)) {
        increase_damping(damping);
        return false;
    }
    const double rho = 0.5 * (phi_squared - trial_squared) / std::max(predicted, std::numeric_limits<double>::min());
    work.result.q.swap(work.q_trial);
    work.phi.swap(work.phi_trial);
    work.result.residual = max_abs(work.phi);
    decrease_damping(damping, rho);
    return true;
}

// Damped steps from q until one reduces ‖Φ‖₂ and is taken (then nullopt), or the status the solve ends with.
std::optional<AssemblyStatus> descend(const Model& model, AssemblyWorkspace& work, const AssemblyOptions& options,
                                      Damping& damping, double phi_squared) {
    AssemblyResult& result = work.result;
    for (;;) {
        if (result.iterations >= options.max_iterations) return AssemblyStatus::iteration_limit;
        ++result.iterations;
        if (!damped_step(work, damping.mu)) {
            damping.mu = std::max(damping.mu, damping.floor);
            increase_damping(damping);
            continue;
        }
        const double largest = work.step.cwiseAbs().maxCoeff();
        if (largest <= 4.0 * epsilon * (1.0 + max_abs_dependent(result.q, work.dependent)))
            return AssemblyStatus::singular;  // stalled: steps below rounding
        if (largest > options.max_step) work.step *= options.max_step / largest;  // the same descent direction
        if (try_step(model, work, damping, phi_squared)) return std::nullopt;
    }
}

// One step taken from q, with Φ_q at the new q (then nullopt), or the status the solve ends with.
std::optional<AssemblyStatus> iterate(const Model& model, AssemblyWorkspace& work, const AssemblyOptions& options,
                                      Damping& damping) {
    if (const std::optional<AssemblyStatus> status = status_at(work, options)) return status;
    const double phi_squared = work.phi.squaredNorm();
    if (stationary(work, options, phi_squared)) return AssemblyStatus::singular;
    work.normal.noalias() = work.A.transpose() * work.A;
    scale_damping(damping, work.normal, options.initial_damping);
    if (const std::optional<AssemblyStatus> status = descend(model, work, options, damping, phi_squared)) return status;
    if (max_abs_dependent(work.result.q, work.dependent) > options.divergence_bound) return AssemblyStatus::diverged;
    constraint_jacobian(model, work.loop, work.result.q, work.Phi_q);
    return std::nullopt;
}

}  // namespace

const char* to_string(AssemblyStatus status) {
    switch (status) {
        case AssemblyStatus::converged: return "converged";
        case AssemblyStatus::iteration_limit: return "iteration_limit";
        case AssemblyStatus::singular: return "singular";
        case AssemblyStatus::diverged: return "diverged";
    }
    return "unknown";
}

const char* to_string(ProjectionStatus status) {
    switch (status) {
        case ProjectionStatus::ok: return "ok";
        case ProjectionStatus::not_square: return "not_square";
        case ProjectionStatus::singular: return "singular";
    }
    return "unknown";
}

AssemblyWorkspace::AssemblyWorkspace(const Model& model) : AssemblyWorkspace(model, model.independent) {}

AssemblyWorkspace::AssemblyWorkspace(const Model& model, std::vector<int> independent_joints)
    : independent(checked_independent(model, std::move(independent_joints))),
      dependent(complement(model.dof(), independent)),
      loop(model),
      // Built here, not assigned: Eigen's LLT(size) leaves its status unset, which a move would read (UBSan).
      llt(static_cast<Eigen::Index>(dependent.size())),
      svd(static_cast<Eigen::Index>(dependent.size()), static_cast<Eigen::Index>(dependent.size()),
          Eigen::ComputeFullU | Eigen::ComputeFullV) {
    const Eigen::Index m = constraint_count(model), dof = model.dof();
    const Eigen::Index k = static_cast<Eigen::Index>(dependent.size()),
                       n = static_cast<Eigen::Index>(independent.size());
    phi.resize(m);
    phi_trial.resize(m);
    Phi_q.resize(m, dof);
    A.resize(m, k);
    normal.resize(k, k);
    damped.resize(k, k);
    gradient.resize(k);
    step.resize(k);
    q_trial.resize(dof);
    Phi_ind.resize(m, n);
    scaled.resize(k, n);
    G.resize(dof, n);
    J.resize(6, dof);
    result.q.resize(dof);
}

const AssemblyResult& assemble(const Model& model, AssemblyWorkspace& work,
                               const Eigen::Ref<const Eigen::VectorXd>& q_start, const AssemblyOptions& options) {
    assert(q_start.size() == model.dof() && work.q_trial.size() == model.dof());
    Damping damping;
    std::optional<AssemblyStatus> status = start(model, work, q_start);
    while (!status) status = iterate(model, work, options, damping);
    return finish(work.result, *status);
}

AssemblyResult assemble(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q_start,
                        const AssemblyOptions& options) {
    AssemblyWorkspace work(model);  // validates the model
    detail::check_joint_vector("assemble", "q_start", q_start.size(), model);
    return assemble(model, work, q_start, options);
}

ProjectionStatus velocity_map(const Model& model, AssemblyWorkspace& work, const Eigen::Ref<const Eigen::VectorXd>& q,
                              Eigen::Ref<Eigen::MatrixXd> G, double min_inverse_condition) {
    assert(q.size() == model.dof() && G.rows() == model.dof() &&
           G.cols() == static_cast<Eigen::Index>(work.independent.size()));
    const ProjectionStatus status = compute_velocity_map(model, work, q, min_inverse_condition);
    G = work.G;
    return status;
}

ProjectionStatus dependent_velocities(const Model& model, AssemblyWorkspace& work,
                                      const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> qdot,
                                      double min_inverse_condition) {
    assert(q.size() == model.dof() && qdot.size() == model.dof());
    const ProjectionStatus status = compute_velocity_map(model, work, q, min_inverse_condition);
    for (const int d : work.dependent) {
        double rate = status == ProjectionStatus::ok ? 0.0 : not_a_number;
        for (std::size_t i = 0; i < work.independent.size(); ++i)
            rate += work.G(d, static_cast<Eigen::Index>(i)) * qdot[work.independent[i]];
        qdot[d] = rate;
    }
    return status;
}

namespace {

template <typename JacobianOf>
ProjectionStatus independent_jacobian(const Model& model, AssemblyWorkspace& work,
                                      const Eigen::Ref<const Eigen::VectorXd>& q, JacobianOf jacobian_of,
                                      Eigen::Ref<Eigen::MatrixXd> J_independent, double min_inverse_condition) {
    assert(J_independent.rows() == 6 && J_independent.cols() == static_cast<Eigen::Index>(work.independent.size()));
    const ProjectionStatus status = compute_velocity_map(model, work, q, min_inverse_condition);
    if (status != ProjectionStatus::ok) {
        J_independent.setConstant(not_a_number);
        return status;
    }
    jacobian_of(work.J);
    J_independent.noalias() = work.J * work.G;
    return status;
}

}  // namespace

ProjectionStatus independent_frame_jacobian(const Model& model, AssemblyWorkspace& work,
                                            const Eigen::Ref<const Eigen::VectorXd>& q, int frame,
                                            Eigen::Ref<Eigen::MatrixXd> J_independent, double min_inverse_condition) {
    return independent_jacobian(
        model, work, q, [&](Jacobian& J) { frame_jacobian(model, work.loop.data, q, frame, J); }, J_independent,
        min_inverse_condition);
}

ProjectionStatus independent_point_jacobian(const Model& model, AssemblyWorkspace& work,
                                            const Eigen::Ref<const Eigen::VectorXd>& q, int point,
                                            Eigen::Ref<Eigen::MatrixXd> J_independent, double min_inverse_condition) {
    return independent_jacobian(
        model, work, q, [&](Jacobian& J) { point_jacobian(model, work.loop.data, q, point, J); }, J_independent,
        min_inverse_condition);
}

}  // namespace kingen::rt
