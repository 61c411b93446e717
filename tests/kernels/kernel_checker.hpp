// Generic checks of one spec's generated kernels, instantiated per spec by kernel_test.cpp.in.
// Kin describes a generated namespace: dof, joint_names, Params, poses<S>(), positions<S>(), and when dof > 0
// also frame_targets<S>() and point_targets<S>() (TargetKernels, from write_targets.cpp) and the generated
// tables jacobians<S>() and jacobian_dots<S>().
#pragma once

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

// The model of the spec the kernels were generated from; they must agree on the joints, in order.
template <class Kin>
model::Model load_model(const std::string& spec) {
    model::Model m = model::load(spec);
    REQUIRE(m.dof() == Kin::dof);
    for (int i = 0; i < Kin::dof; ++i) CHECK(Kin::joint_names[static_cast<std::size_t>(i)] == m.joints[i].name);
    return m;
}

// Calls visit(target<S>, target<double>) for every Jacobian target (TargetKernels), frames first.
template <class Kin, class S, class Visit>
void for_each_target(Visit&& visit) {
    const auto each = [&](const auto& targets, const auto& references) {
        for (std::size_t i = 0; i < targets.size(); ++i) visit(targets[i], references[i]);
    };
    each(Kin::template frame_targets<S>(), Kin::template frame_targets<double>());
    each(Kin::template point_targets<S>(), Kin::template point_targets<double>());
}

// Calls visit(name, f<S>, f<double>) for every pose, position, Jacobian and J̇q̇ kernel, each bound to a function
// of q alone: parameters at the spec's values, J̇q̇ at the joint rates qdot. (Combined kernels: jacobian_checker.)
template <class Kin, class S, class Visit>
void for_each_kernel(const Eigen::Matrix<double, Kin::dof, 1>& qdot, Visit&& visit) {
    // One closure type per kernel signature, so that visit is instantiated once per signature (compile time).
    const auto of_q = [](auto kernel) { return [kernel](const auto& q) { return kernel(q, {}); }; };
    const auto of_q_at = [](auto kernel, const auto& rates) {
        return [kernel, &rates](const auto& q) { return kernel(q, rates, {}); };
    };
    const auto& poses = Kin::template poses<S>();
    const auto& positions = Kin::template positions<S>();
    for (std::size_t i = 0; i < poses.size(); ++i)
        visit("pose_" + std::string(poses[i].frame), of_q(poses[i].function),
              of_q(Kin::template poses<double>()[i].function));
    for (std::size_t i = 0; i < positions.size(); ++i)
        visit("position_" + std::string(positions[i].point), of_q(positions[i].function),
              of_q(Kin::template positions<double>()[i].function));
    if constexpr (Kin::dof > 0) {
        const Eigen::Matrix<S, Kin::dof, 1> rates = qdot.template cast<S>();
        for_each_target<Kin, S>([&](const auto& t, const auto& reference) {
            const std::string name(t.name);
            visit("jacobian_" + name, of_q(t.jacobian), of_q(reference.jacobian));
            if constexpr (is_frame_target<decltype(t)>)
                visit("body_jacobian_" + name, of_q(t.body_jacobian), of_q(reference.body_jacobian));
            visit("jacobian_dot_qdot_" + name, of_q_at(t.jacobian_dot_qdot, rates),
                  of_q_at(reference.jacobian_dot_qdot, qdot));
        });
    }
}

// Every kernel equals rt::forward_kinematics on the same model, parameters at the spec's values.
template <class Kin>
void check_against_runtime(const std::string& spec) {
    const model::Model m = load_model<Kin>(spec);
    const rt::Model runtime = model::to_runtime(m, model::parameter_values(m));
    rt::Data data(runtime);
    const auto& poses = Kin::template poses<double>();
    const auto& positions = Kin::template positions<double>();
    // A kernel for every frame but world and for every point, so nothing escapes the comparison.
    REQUIRE(poses.size() + 1 == runtime.frames.size());
    REQUIRE(positions.size() == runtime.points.size());
    std::vector<int> frames, points;
    for (const auto& k : poses) frames.push_back(runtime.frame_index(k.frame));
    for (const auto& k : positions) points.push_back(runtime.point_index(k.point));
    REQUIRE(std::count(frames.begin(), frames.end(), -1) == 0);
    REQUIRE(std::count(points.begin(), points.end(), -1) == 0);
    ConfigurationSampler sample(m);
    Worst worst;
    for (int n = 0; n < configurations; ++n) {
        const Eigen::VectorXd q = sample();
        const Eigen::Matrix<double, Kin::dof, 1> qk = q;
        rt::forward_kinematics(runtime, data, q);
        for (std::size_t i = 0; i < poses.size(); ++i)
            worst.update(deviation(poses[i].function(qk, {}), data.poses[frames[i]]),
                         "pose_" + std::string(poses[i].frame), q);
        for (std::size_t i = 0; i < positions.size(); ++i)
            worst.update(deviation(positions[i].function(qk, {}), data.positions[points[i]]),
                         "position_" + std::string(positions[i].point), q);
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
