// Generic checks of one spec's kernels generated with --simd against the same spec generated without, instantiated
// per spec by simd_test.cpp.in. Scalar and Simd describe the two namespaces: dof, Params and the generated tables
// poses<S>(), positions<S>(), and when dof > 0 jacobians<S>() and jacobian_dots<S>(); Simd also dof and Batch.
#pragma once

#include "test_support.hpp"

#include "kingen/model/build.hpp"

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <type_traits>
#include <vector>

namespace kingen::simd_tests {

using kernel_tests::configurations;
using kernel_tests::Worst;

// The largest relative deviation from the scalar path allowed.
inline constexpr double tolerance = 1e-15;

// How far a is from the scalar path's b, relative to b's largest entry (at least 1): sin and cos to 1 ulp move
// each entry by a few ulps of the terms it sums.
template <class A, class B>
double relative_deviation(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
    return kernel_tests::deviation(a, b) / std::max(1.0, b.cwiseAbs().maxCoeff());
}

// Calls visit(name, simd kernel for S, scalar kernel for double) for every kernel of the generated tables, both
// as functions of (q, qdot) at the spec's parameter values.
template <class Scalar, class Simd, class S, class Visit>
void for_each_kernel(Visit&& visit) {
    const auto of_q = [](auto kernel) { return [kernel](const auto& q, const auto&) { return kernel(q, {}); }; };
    const auto of_q_qdot = [](auto kernel) {
        return [kernel](const auto& q, const auto& qdot) { return kernel(q, qdot, {}); };
    };
    const auto each = [&](const std::string& kind, const auto& simd, const auto& scalar, auto bind, auto key) {
        REQUIRE(simd.size() == scalar.size());
        for (std::size_t i = 0; i < simd.size(); ++i)
            visit(kind + std::string(key(simd[i])), bind(simd[i].function), bind(scalar[i].function));
    };
    each("pose_", Simd::template poses<S>(), Scalar::template poses<double>(), of_q, [](const auto& k) { return k.frame; });
    each("position_", Simd::template positions<S>(), Scalar::template positions<double>(), of_q,
         [](const auto& k) { return k.point; });
    if constexpr (Simd::dof > 0) {
        const auto target = [](const auto& k) { return k.target; };
        each("jacobian_", Simd::template jacobians<S>(), Scalar::template jacobians<double>(), of_q, target);
        each("jacobian_dot_qdot_", Simd::template jacobian_dots<S>(), Scalar::template jacobian_dots<double>(),
             of_q_qdot, target);
    }
}

// Every --simd kernel for double equals the scalar kernel.
template <class Scalar, class Simd>
void check_double(const std::string& spec) {
    const model::Model m = model::load(spec);
    kernel_tests::ConfigurationSampler sample(m);
    kernel_tests::RateSampler rates(Simd::dof);
    Worst worst;
    for (int n = 0; n < configurations; ++n) {
        const Eigen::VectorXd at = sample();  // kept dynamic: GCC warns about Eigen's fixed-to-dynamic copy under AVX
        const Eigen::Matrix<double, Simd::dof, 1> q = at, qdot = rates();
        for_each_kernel<Scalar, Simd, double>([&](const std::string& name, auto simd, auto scalar) {
            worst.update(relative_deviation(simd(q, qdot), scalar(q, qdot)), name, at);
        });
    }
    kernel_tests::report(m.name + " --simd double vs scalar (relative)", worst, tolerance);
}

// Every --simd kernel evaluated for a Batch of configurations equals the scalar kernel lane by lane.
template <class Scalar, class Simd>
void check_batch(const std::string& spec) {
    using Batch = typename Simd::Batch;
    constexpr int lanes = static_cast<int>(Batch::size);
    const model::Model m = model::load(spec);
    kernel_tests::ConfigurationSampler sample(m);
    kernel_tests::RateSampler rates(Simd::dof);
    Worst worst;
    for (int n = 0; n < configurations / lanes; ++n) {
        std::vector<Eigen::VectorXd> at(lanes);  // dynamic, as in check_double
        std::vector<Eigen::Matrix<double, Simd::dof, 1>> q(lanes), qdot(lanes);
        for (int k = 0; k < lanes; ++k) {
            at[k] = sample();
            q[k] = at[k];
            qdot[k] = rates();
        }
        Eigen::Matrix<Batch, Simd::dof, 1> q_lanes, qdot_lanes;
        for (int j = 0; j < Simd::dof; ++j) {
            double a[lanes], b[lanes];
            for (int k = 0; k < lanes; ++k) {
                a[k] = q[k][j];
                b[k] = qdot[k][j];
            }
            q_lanes[j] = Batch::load_unaligned(a);
            qdot_lanes[j] = Batch::load_unaligned(b);
        }
        for_each_kernel<Scalar, Simd, Batch>([&](const std::string& name, auto simd, auto scalar) {
            const auto result = simd(q_lanes, qdot_lanes);
            for (int k = 0; k < lanes; ++k) {
                const auto expected = scalar(q[k], qdot[k]);
                std::decay_t<decltype(expected)> lane;
                for (Eigen::Index e = 0; e < expected.size(); ++e) lane.data()[e] = result.data()[e].get(k);
                worst.update(relative_deviation(lane, expected), name, at[k]);
            }
        });
    }
    kernel_tests::report(m.name + " --simd Batch lanes vs scalar (relative)", worst, tolerance);
}

}  // namespace kingen::simd_tests
