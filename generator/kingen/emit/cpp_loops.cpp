#include "kingen/emit/cpp_loops.hpp"

#include "kingen/emit/wrap_lines.hpp"
#include "kingen/ir/kernel_kind.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace kingen::emit {
namespace {

std::vector<int> dependent_joints(const model::Model& model) {
    std::vector<int> out;
    for (int j = 0; j < model.dof(); ++j)
        if (std::find(model.independent.begin(), model.independent.end(), j) == model.independent.end()) out.push_back(j);
    return out;
}

}  // namespace

bool square_partition(const model::Model& model) {
    return !model.independent.empty() && model.constraint_count() == model.dof() - static_cast<int>(model.independent.size());
}

std::string cpp_loop_declarations(const model::Model& model) {
    // Declared for every chain (0 without loops), so that the loop kernels' tables are there for any chain.
    std::string out = fmt::format("\n// Closed loops: the number of closure constraints (rows of Phi).\n"
                                  "inline constexpr int constraint_count = {};\n",
                                  model.constraint_count());
    if (model.independent.empty()) return out;
    out += fmt::format("// The spec's independent (actuated) joints and the others, as indices into q.\n"
                       "inline constexpr int independent_count = {};\n"
                       "inline constexpr std::array<int, independent_count> independent_joints = {{{}}};\n"
                       "inline constexpr std::array<int, dof - independent_count> dependent_joints = {{{}}};\n",
                       model.independent.size(), fmt::join(model.independent, ", "), fmt::join(dependent_joints(model), ", "));
    return out;
}

std::string cpp_loop_projections(const model::Model& model) {
    if (!square_partition(model)) return "";
    std::string out = R"(
// dq/dq_independent (dof × independent_count) on the constraint manifold: identity rows for the independent
// joints, -Phi_dep^-1 Phi_ind for the dependent ones. Phi_dep must be regular (no singular configuration).
template <class S = double>
Eigen::Matrix<S, dof, independent_count> joint_map(const Eigen::Matrix<S, dof, 1>& q, const Params& p = {}) noexcept {
    const Eigen::Matrix<S, constraint_count, dof> Phi_q = @constraint_jacobian@(q, p);
    Eigen::Matrix<S, constraint_count, dof - independent_count> dependent;
    Eigen::Matrix<S, constraint_count, independent_count> independent;
    for (int i = 0; i < dof - independent_count; ++i) dependent.col(i) = Phi_q.col(dependent_joints[i]);
    for (int i = 0; i < independent_count; ++i) independent.col(i) = Phi_q.col(independent_joints[i]);
    const Eigen::Matrix<S, dof - independent_count, independent_count> solved =
        -dependent.partialPivLu().solve(independent);
    Eigen::Matrix<S, dof, independent_count> map = Eigen::Matrix<S, dof, independent_count>::Zero();
    for (int i = 0; i < independent_count; ++i) map(independent_joints[i], i) = S(1);
    for (int i = 0; i < dof - independent_count; ++i) map.row(dependent_joints[i]) = solved.row(i);
    return map;
}

// The dependent joints' velocities from the independent ones': Phi_dep qd_dep = -Phi_ind qd_ind.
template <class S = double>
Eigen::Matrix<S, dof - independent_count, 1> dependent_velocities(
    const Eigen::Matrix<S, dof, 1>& q, const Eigen::Matrix<S, independent_count, 1>& qd_independent,
    const Params& p = {}) noexcept {
    const Eigen::Matrix<S, dof, 1> qd = joint_map(q, p) * qd_independent;
    Eigen::Matrix<S, dof - independent_count, 1> dependent;
    for (int i = 0; i < dof - independent_count; ++i) dependent[i] = qd[dependent_joints[i]];
    return dependent;
}
)";
    const std::string jacobian_kernel = ir::kernel_name(ir::KernelKind::constraint_jacobian, "");
    out.replace(out.find("@constraint_jacobian@"), std::string("@constraint_jacobian@").size(), jacobian_kernel);
    for (const model::Target& t : model.jacobians)
        out += wrap_lines(fmt::format(R"(
// The Jacobian of {0} with respect to the independent joints only: J_ind + J_dep (-Phi_dep^-1 Phi_ind).
template <class S = double>
Eigen::Matrix<S, 6, independent_count> independent_{1}(const Eigen::Matrix<S, dof, 1>& q,
    const Params& p = {{}}) noexcept {{
    return {1}(q, p) * joint_map(q, p);
}}
)", model.name_of(t), ir::kernel_name(ir::KernelKind::jacobian, model.name_of(t))));
    return out;
}


}  // namespace kingen::emit
