// Generic checks of one spec's generated kernels, instantiated per spec by kernel_test.cpp.in.
// Kin describes a generated header (KINGEN_TEST_HEADER, kernel_tables.hpp): dof, joint_names, Params and its
// tables Tables<S>.
#pragma once

#include "kernel_tables.hpp"
#include "target_kernels.hpp"
#include "test_support.hpp"

#include "kingen/model/build.hpp"
#include "kingen/model/to_runtime.hpp"

#include <kingen/rt/data.hpp>
#include <kingen/rt/forward_kinematics.hpp>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <type_traits>
#include <vector>

namespace kingen::kernel_tests {

// Calls visit(name, f<S>, f<double>) for every pose, position, Jacobian, body Jacobian and J̇q̇ kernel, each bound
// to a function of q alone: parameters at the spec's values, J̇q̇ at the joint rates qdot. (Combined kernels:
// jacobian_checker; orientation and loop kernels: tests/orientation, tests/loops and tests/simd.)
template <class Kin, class S, class Visit>
void for_each_kernel(const Eigen::Matrix<double, Kin::dof, 1>& qdot, Visit&& visit) {
    using T = typename Kin::template Tables<S>;
    using D = typename Kin::template Tables<double>;
    // One closure type per kernel signature, so that visit is instantiated once per signature (compile time).
    const auto of_q = [](auto kernel) { return [kernel](const auto& q) { return kernel(q, {}); }; };
    const auto of_q_at = [](auto kernel, const auto& rates) {
        return [kernel, &rates](const auto& q) { return kernel(q, rates, {}); };
    };
    const auto each = [&](const auto& table, const auto& reference, const auto& bind, const auto& bind_reference) {
        for (std::size_t i = 0; i < table.entries.size(); ++i)
            visit(std::string(table.entries[i].name), bind(table.entries[i].function),
                  bind_reference(reference.entries[i].function));
    };
    each(T::pose(), D::pose(), of_q, of_q);
    each(T::position(), D::position(), of_q, of_q);
    if constexpr (Kin::dof > 0) {
        const Eigen::Matrix<S, Kin::dof, 1> rates = qdot.template cast<S>();
        each(T::jacobian(), D::jacobian(), of_q, of_q);
        each(T::body_jacobian(), D::body_jacobian(), of_q, of_q);
        each(T::jacobian_dot_qdot(), D::jacobian_dot_qdot(), [&](auto kernel) { return of_q_at(kernel, rates); },
             [&](auto kernel) { return of_q_at(kernel, qdot); });
    }
}

// Every kernel equals rt::forward_kinematics on the same model, parameters at the spec's values.
template <class Kin>
void check_against_runtime(const std::string& spec) {
    const model::Model m = load_model<Kin>(spec);
    const rt::Model runtime = model::to_runtime(m, model::parameter_values(m));
    rt::Data data(runtime);
    const auto& poses = Kin::template Tables<double>::pose().entries;
    const auto& positions = Kin::template Tables<double>::position().entries;
    // A kernel for every frame but world and for every point, so nothing escapes the comparison.
    REQUIRE(poses.size() + 1 == runtime.frames.size());
    REQUIRE(positions.size() == runtime.points.size());
    std::vector<int> frames, points;
    for (const auto& k : poses) frames.push_back(runtime.frame_index(k.target));
    for (const auto& k : positions) points.push_back(runtime.point_index(k.target));
    REQUIRE(std::count(frames.begin(), frames.end(), -1) == 0);
    REQUIRE(std::count(points.begin(), points.end(), -1) == 0);
    ConfigurationSampler sample(m);
    Worst worst;
    for (int n = 0; n < configurations; ++n) {
        const Eigen::VectorXd q = sample();
        const Eigen::Matrix<double, Kin::dof, 1> qk = q;
        rt::forward_kinematics(runtime, data, q);
        for (std::size_t i = 0; i < poses.size(); ++i)
            worst.update(deviation(poses[i].function(qk, {}), data.poses[frames[i]]), std::string(poses[i].name), q);
        for (std::size_t i = 0; i < positions.size(); ++i)
            worst.update(deviation(positions[i].function(qk, {}), data.positions[points[i]]),
                         std::string(positions[i].name), q);
    }
    report("double kernels vs runtime", worst, 1e-12);
}

// S = float compiles and stays within single precision of the double kernels: deviation relative to
// max(1, max |entry|), since positions scale with the chain's size. 1e-5 is about 84 float epsilons: rounding
// q to float alone costs up to 2 pi * 6e-8 per joint.
template <class Kin>
void check_float(const std::string& spec) {
    ConfigurationSampler sample(load_model<Kin>(spec));
    RateSampler rates(Kin::dof);
    Worst worst;
    for (int n = 0; n < configurations; ++n) {
        const Eigen::VectorXd q = sample();
        const Eigen::Matrix<double, Kin::dof, 1> qd = q;
        const Eigen::Matrix<float, Kin::dof, 1> qf = qd.template cast<float>();
        for_each_kernel<Kin, float>(rates(), [&](const std::string& name, auto kernel_f, auto kernel_d) {
            const auto reference = kernel_d(qd);
            const double scale = std::max(1.0, reference.cwiseAbs().maxCoeff());
            worst.update(deviation(kernel_f(qf), reference) / scale, name, q);
        });
    }
    report("float kernels vs double kernels, relative", worst, 1e-5);
}

// S = AutoDiffScalar: values equal the double kernels, derivatives match central differences of them.
template <class Kin>
void check_autodiff(const std::string& spec) {
    constexpr int dof = Kin::dof;
    using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, dof, 1>>;
    // Central difference step: truncation ~h^2, rounding ~1e-16 |entry| / h, both far below the tolerance.
    constexpr double h = 1e-5;
    ConfigurationSampler sample(load_model<Kin>(spec));
    RateSampler rates(dof);
    Worst worst_value, worst_derivative;
    for (int n = 0; n < configurations; ++n) {
        const Eigen::VectorXd q = sample();
        const Eigen::Matrix<double, dof, 1> qd = q;
        Eigen::Matrix<AD, dof, 1> qa;
        for (int j = 0; j < dof; ++j) qa[j] = AD(qd[j], dof, j);
        for_each_kernel<Kin, AD>(rates(), [&](const std::string& name, auto kernel_ad, auto kernel_d) {
            const auto result = kernel_ad(qa);
            const auto value = result.unaryExpr([](const AD& x) { return x.value(); });
            worst_value.update(deviation(value, kernel_d(qd)), name, q);
            for (int j = 0; j < dof; ++j) {
                const Eigen::Matrix<double, dof, 1> step = h * Eigen::Matrix<double, dof, 1>::Unit(j);
                const auto central = ((kernel_d(qd + step) - kernel_d(qd - step)) / (2 * h)).eval();
                const auto derivative = result.unaryExpr([j](const AD& x) { return x.derivatives()[j]; });
                worst_derivative.update(deviation(derivative, central),
                                        name + " d/d" + std::string(Kin::joint_names[static_cast<std::size_t>(j)]), q);
            }
        });
    }
    report("AutoDiff values vs double kernels", worst_value, 1e-12);
    report("AutoDiff derivatives vs central differences", worst_derivative, 1e-6);
}

}  // namespace kingen::kernel_tests
