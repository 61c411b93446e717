// Checks of one spec's kernels generated with --simd against the same spec generated without, over the list of
// every kernel that write_kernel_list.cpp writes per spec. Each entry of the list is
// visit(name, simd, scalar, batch): simd and scalar map (q, qdot) to the kernel's outputs stacked in one column
// (stack), batch maps configurations to one such column each through the kernel's _batch twin (stack_each), or
// is nullptr where there is none.
#pragma once

#include "test_support.hpp"

#include "kingen/model/build.hpp"

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace kingen::simd_tests {

using kernel_tests::configurations;
using kernel_tests::Worst;

// The error allowed where a kernel is well-conditioned, relative to the output's largest entry (at least 1): sin
// and cos to 1 ulp (the scalar ones to 0.5) move each entry by a few ulps of the terms it sums.
inline constexpr double tolerance = 2e-15;

template <class A, class B>
double relative_deviation(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
    return kernel_tests::deviation(a, b) / std::max(1.0, b.cwiseAbs().maxCoeff());
}

// How far a vector kernel's value is from the exact one (the scalar kernel in long double), in units of what is
// allowed there. Errors are relative to the exact value's largest entry (at least 1). Where the scalar kernel is
// well-conditioned (moving the joint values by 1 ulp of 1 moves it by at most 4 ulps), the allowance is the
// tolerance or 8 × the larger of the scalar kernel's own error and that move. Where it is ill-conditioned (a closure's
// orientation rows near a half turn, far from closing: sqrt of a near-zero difference of cosines), a 1-ulp
// difference in a cosine moves the result by orders of magnitude more than any 1-ulp move of the joints could
// show; there the allowance is 100 × the larger of the scalar error and that move, which still fails a wrong lane
// or a wrong angle by far.
template <int dof, class Scalar, class Value>
double excess(const Value& simd_value, Scalar scalar, const Eigen::Matrix<double, dof, 1>& q,
              const Eigen::Matrix<double, dof, 1>& qdot) {
    const Eigen::Matrix<long double, Eigen::Dynamic, 1> exact =
        scalar(q.template cast<long double>(), qdot.template cast<long double>());
    const auto error = [&](const auto& value) {
        return static_cast<double>((value.template cast<long double>() - exact).cwiseAbs().maxCoeff() /
                                   std::max(1.0L, exact.cwiseAbs().maxCoeff()));
    };
    if (!simd_value.allFinite()) return std::numeric_limits<double>::infinity();
    const Eigen::VectorXd at_q = scalar(q, qdot);
    double moved_by = 0;
    for (const double sign : {1.0, -1.0}) {
        Eigen::Matrix<double, dof, 1> moved = q;
        for (int i = 0; i < dof; ++i) moved[i] += ((i % 2) ? sign : -sign) * 0x1p-52 * std::max(1.0, std::abs(q[i]));
        moved_by = std::max(moved_by, relative_deviation(scalar(moved, qdot), at_q));
    }
    const bool well_conditioned = moved_by <= 4 * 0x1p-52;
    const double scalar_error = std::max(error(at_q), moved_by);
    const double allowance = well_conditioned ? std::max(tolerance, 8 * scalar_error) : 100 * scalar_error;
    return error(simd_value) / allowance;
}

// The matrices' entries one after the other, in memory (column-major) order.
template <class M0, class... M>
Eigen::Matrix<typename M0::Scalar, Eigen::Dynamic, 1> stack(const M0& m0, const M&... m) {
    Eigen::Matrix<typename M0::Scalar, Eigen::Dynamic, 1> out(m0.size() + (static_cast<Eigen::Index>(m.size()) + ... + 0));
    out.head(m0.size()) = m0.reshaped();
    [[maybe_unused]] Eigen::Index at = m0.size();
    ((out.segment(at, m.size()) = m.reshaped(), at += m.size()), ...);
    return out;
}

// stack(m[i]...) for every configuration i.
template <class... M>
std::vector<Eigen::VectorXd> stack_each(const std::vector<M>&... m) {
    const std::size_t n = std::min({m.size()...});
    std::vector<Eigen::VectorXd> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(stack(m[i]...));
    return out;
}

// Every --simd kernel is as close to the exact value as the scalar kernel, at seeded random configurations and
// rates.
template <int dof, class ForEach>
void check_kernels(const std::string& spec, ForEach for_each) {
    const model::Model m = model::load(spec);
    kernel_tests::ConfigurationSampler sample(m);
    kernel_tests::RateSampler rates(dof);
    Worst worst;
    int kernels = 0;
    for (int n = 0; n < configurations; ++n) {
        const Eigen::VectorXd at = sample();  // kept dynamic: GCC warns about Eigen's fixed-to-dynamic copy under AVX
        const Eigen::Matrix<double, dof, 1> q = at, qdot = rates();
        kernels = 0;
        for_each([&](const char* name, auto simd, auto scalar, auto) {
            worst.update(excess<dof>(simd(q, qdot), scalar, q, qdot), name, at);
            ++kernels;
        });
    }
    CHECK(kernels > 0);
    kernel_tests::report(m.name + ": " + std::to_string(kernels) + " --simd kernels, error in units of the allowance",
                         worst, 1.0);
}

// Every _batch function is as close to the exact value as its scalar kernel, for counts that fill no lane, part of one batch, one batch,
// one and a part, and many.
template <int dof, class ForEach>
void check_batches(const std::string& spec, ForEach for_each) {
    const model::Model m = model::load(spec);
    kernel_tests::ConfigurationSampler sample(m);
    for (const std::size_t count : {0, 1, 3, 4, 5, 8, 1001}) {
        std::vector<Eigen::VectorXd> at(count);
        std::vector<Eigen::Matrix<double, dof, 1>> q(count);
        for (std::size_t i = 0; i < count; ++i) q[i] = at[i] = sample();
        const Eigen::Matrix<double, dof, 1> no_rates = Eigen::Matrix<double, dof, 1>::Zero();
        Worst worst;
        int batches = 0;
        for_each([&](const char* name, auto, auto scalar, auto batch) {
            if constexpr (!std::is_same_v<decltype(batch), std::nullptr_t>) {
                const std::vector<Eigen::VectorXd> out = batch(q);
                REQUIRE(out.size() == count);
                for (std::size_t i = 0; i < count; ++i) worst.update(excess<dof>(out[i], scalar, q[i], no_rates), name, at[i]);
                ++batches;
            }
        });
        CHECK(batches > 0);
        kernel_tests::report(m.name + ": " + std::to_string(batches) + " _batch functions at " + std::to_string(count) +
                                 " configurations, error in units of the allowance",
                             worst, 1.0);
    }
}

}  // namespace kingen::simd_tests
