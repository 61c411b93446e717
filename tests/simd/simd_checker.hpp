// Checks of one spec's kernels generated with --simd against the same spec generated without, over every table
// of both headers (kernel_tables.hpp): each --simd kernel against the scalar kernel of the same name, and each
// _batch function against the scalar kernel it batches. Outputs are compared stacked in one column (stack).
#pragma once

#include "kernel_tables.hpp"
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

// A kernel's outputs at (q, qd) stacked in one column, whichever of qd and the singular flag its kind takes; q and qd
// may be expressions (the kernel's argument type converts them).
template <class M, class Q, class P, class A, class B>
auto call(M (*kernel)(const Q&, const P&) noexcept, const A& q, const B&) {
    return stack(kernel(q, {}));
}
template <class M, class Q, class P, class A, class B>
auto call(M (*kernel)(const Q&, const Q&, const P&) noexcept, const A& q, const B& qd) {
    return stack(kernel(q, qd, {}));
}
template <class M, class Q, class P, class A, class B>
auto call(M (*kernel)(const Q&, const P&, bool*) noexcept, const A& q, const B&) {
    return stack(kernel(q, {}, nullptr));
}
template <class Q, class X, class J, class P, class A, class B>
auto call(void (*kernel)(const Q&, X&, J&, const P&) noexcept, const A& q, const B&) {
    X x;
    J jacobian;
    kernel(q, x, jacobian, {});
    return stack(x, jacobian);
}

// A _batch function's outputs at every configuration of q, one column each.
template <class Q, class M, class P>
std::vector<Eigen::VectorXd> call_batch(void (*batch)(const Q*, M*, std::size_t, const P&) noexcept,
                                        const std::vector<Q>& q) {
    std::vector<M> out(q.size());
    batch(q.data(), out.data(), q.size(), {});
    return stack_each(out);
}
template <class Q, class X, class J, class P>
std::vector<Eigen::VectorXd> call_batch(void (*batch)(const Q*, X*, J*, std::size_t, const P&) noexcept,
                                        const std::vector<Q>& q) {
    std::vector<X> x(q.size());
    std::vector<J> jacobian(q.size());
    batch(q.data(), x.data(), jacobian.data(), q.size(), {});
    return stack_each(x, jacobian);
}

// The scalar kernel as excess() takes it: (q, qd) in long double or double to its stacked outputs.
template <class Exact, class Double>
auto scalar_kernel(Exact* exact, Double* in_double) {
    return [exact, in_double](const auto& q, const auto& qd) {
        if constexpr (std::is_same_v<typename std::decay_t<decltype(q)>::Scalar, long double>)
            return call(exact, q, qd);
        else
            return call(in_double, q, qd);
    };
}

// The index of the entry named `name` in a table, or its size.
template <class Table>
std::size_t index_of(const Table& table, std::string_view name) {
    return static_cast<std::size_t>(
        std::find_if(table.entries.begin(), table.entries.end(), [&](const auto& e) { return e.name == name; }) -
        table.entries.begin());
}

// Every --simd kernel is as close to the exact value as the scalar kernel, at seeded random configurations and
// rates: Simd the --simd header's Tables<double>, Exact and Scalar the scalar header's Tables<long double> and
// Tables<double>, which list the same kernels in the same order.
template <int dof, class Simd, class Exact, class Scalar>
void check_kernels(const std::string& spec) {
    const model::Model m = model::load(spec);
    kernel_tests::for_each_table<Simd, Scalar>([&](const auto& simd, const auto& scalar) {
        INFO("table " << simd.name << "_kernels");
        REQUIRE(simd.entries.size() == scalar.entries.size());
        for (std::size_t i = 0; i < simd.entries.size(); ++i) REQUIRE(simd.entries[i].name == scalar.entries[i].name);
    });
    kernel_tests::ConfigurationSampler sample(m);
    kernel_tests::RateSampler rates(dof);
    Worst worst;
    int kernels = 0;
    for (int n = 0; n < configurations; ++n) {
        const Eigen::VectorXd at = sample();  // kept dynamic: GCC warns about Eigen's fixed-to-dynamic copy under AVX
        const Eigen::Matrix<double, dof, 1> q = at, qdot = rates();
        kernels = 0;
        kernel_tests::for_each_table<Simd, Exact, Scalar>([&](const auto& simd, const auto& exact, const auto& scalar) {
            for (std::size_t i = 0; i < simd.entries.size(); ++i) {
                const auto kernel = scalar_kernel(exact.entries[i].function, scalar.entries[i].function);
                worst.update(excess<dof>(call(simd.entries[i].function, q, qdot), kernel, q, qdot),
                             std::string(simd.entries[i].name), at);
                ++kernels;
            }
        });
    }
    CHECK(kernels > 0);
    kernel_tests::report(m.name + ": " + std::to_string(kernels) + " --simd kernels, error in units of the allowance",
                         worst, 1.0);
}

// Every _batch function is as close to the exact value as its scalar kernel, for counts that fill no lane, part
// of one batch, one batch, one and a part, and many: Batch the --simd header's batch tables, Exact and Scalar as
// for check_kernels. A _batch function takes configurations, so a chain without joints has none: there every
// _batch table must be empty.
template <int dof, class Batch, class Exact, class Scalar>
void check_batches(const std::string& spec) {
    if constexpr (dof == 0) {
        kernel_tests::for_each_batch_table<Batch>([](const auto& batch) {
            INFO("table " << batch.name << "_batch_kernels");
            CHECK(batch.entries.empty());
        });
    } else {
        const model::Model m = model::load(spec);
        kernel_tests::ConfigurationSampler sample(m);
        for (const std::size_t count : {0, 1, 3, 4, 5, 8, 1001}) {
            std::vector<Eigen::VectorXd> at(count);
            std::vector<Eigen::Matrix<double, dof, 1>> q(count);
            for (std::size_t i = 0; i < count; ++i) q[i] = at[i] = sample();
            const Eigen::Matrix<double, dof, 1> no_rates = Eigen::Matrix<double, dof, 1>::Zero();
            Worst worst;
            int batches = 0;
            kernel_tests::for_each_batch_table<Batch, Exact, Scalar>([&](const auto& batch, const auto& exact,
                                                                         const auto& scalar) {
                for (const auto& entry : batch.entries) {
                    INFO(entry.name << "_batch");
                    const std::size_t i = index_of(scalar, entry.name);
                    REQUIRE(i < scalar.entries.size());
                    const auto kernel = scalar_kernel(exact.entries[i].function, scalar.entries[i].function);
                    const std::vector<Eigen::VectorXd> out = call_batch(entry.function, q);
                    REQUIRE(out.size() == count);
                    for (std::size_t c = 0; c < count; ++c)
                        worst.update(excess<dof>(out[c], kernel, q[c], no_rates), std::string(entry.name), at[c]);
                    ++batches;
                }
            });
            CHECK(batches > 0);
            kernel_tests::report(m.name + ": " + std::to_string(batches) + " _batch functions at " +
                                     std::to_string(count) + " configurations, error in units of the allowance",
                                 worst, 1.0);
        }
    }
}

}  // namespace kingen::simd_tests
