// Test helpers around rt::assemble, shared by the runtime's assembly tests and the loop-spec tests: the
// independent joints' values, and re-assembly after moving them.
#pragma once

#include "kingen/rt/assembly.hpp"

#include <Eigen/Core>
#include <catch2/catch.hpp>

namespace kingen::rt::test {

// q's independent joints, in the workspace's order.
inline Eigen::VectorXd independent_values(const AssemblyWorkspace& work, const Eigen::VectorXd& q) {
    Eigen::VectorXd v(static_cast<Eigen::Index>(work.independent.size()));
    for (std::size_t i = 0; i < work.independent.size(); ++i)
        v[static_cast<Eigen::Index>(i)] = q[work.independent[i]];
    return v;
}

// Re-assembles with the independent joints moved to q_ind, starting from q (a nearby assembled
// configuration), and requires convergence. The tolerance is tighter than the default, so that differences of
// assembled configurations over h are accurate: with ‖Φ‖∞ <= 1e-14 (about 50 ulps of the mechanisms' sizes) the
// dependent joints are off by ~1e-14 / σ_min(Φ_dep).
inline Eigen::VectorXd reassemble(const Model& model, AssemblyWorkspace& work, Eigen::VectorXd q,
                                  const Eigen::VectorXd& q_ind) {
    for (std::size_t i = 0; i < work.independent.size(); ++i)
        q[work.independent[i]] = q_ind[static_cast<Eigen::Index>(i)];
    AssemblyOptions tight;
    tight.tolerance = 1e-14;
    const AssemblyResult& result = assemble(model, work, q, tight);
    REQUIRE(result.status == AssemblyStatus::converged);
    return result.q;
}

}  // namespace kingen::rt::test
