// The --simd support of the UR5 and Panda headers: detail::SinCos against std::sin/cos and a long double
// reference, and the _batch functions against the scalar kernels, for batch sizes that fill no lane, some lanes,
// all lanes and more. Built twice: for this machine (AVX2 where it has it) and for the x86-64 baseline (SSE2).
#include "panda.hpp"
#include "panda_simd.hpp"
#include "ur5.hpp"
#include "ur5_simd.hpp"

#include "simd_checker.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

namespace st = kingen::simd_tests;

// |x − reference| in units in the last place of the reference's double.
double ulps(double x, long double reference) {
    const double r = static_cast<double>(reference);
    const double ulp = std::nextafter(std::fabs(r), INFINITY) - std::fabs(r);
    return static_cast<double>(std::fabs(static_cast<long double>(x) - reference)) / ulp;
}

template <int dof>
std::vector<Eigen::Matrix<double, dof, 1>> random_configurations(std::size_t count, std::mt19937& rng) {
    std::uniform_real_distribution<double> angle(-2 * EIGEN_PI, 2 * EIGEN_PI);
    std::vector<Eigen::Matrix<double, dof, 1>> q(count);
    for (auto& x : q) x = Eigen::Matrix<double, dof, 1>::NullaryExpr([&] { return angle(rng); });
    return q;
}

// The counts a batch function must handle: none, part of one batch, one, one and a part, many.
const std::size_t counts[] = {0, 1, 3, 4, 5, 8, 1001};

// pose_<F>_batch against pose_<F>; one output past count must stay as it was.
template <int dof, class Batch, class Scalar>
void check_pose_batch(const std::string& name, Batch batch, Scalar scalar) {
    std::mt19937 rng(11);
    for (const std::size_t count : counts) {
        const auto q = random_configurations<dof>(count, rng);
        std::vector<Eigen::Matrix4d> H(count + 1, Eigen::Matrix4d::Constant(-7.0));
        batch(q.data(), H.data(), count);
        st::Worst worst;
        for (std::size_t i = 0; i < count; ++i) worst.update(st::relative_deviation(H[i], scalar(q[i])), name, q[i]);
        CHECK(H[count] == Eigen::Matrix4d::Constant(-7.0));
        kingen::kernel_tests::report(name + "_batch, " + std::to_string(count) + " configurations", worst, st::tolerance);
    }
}

// pose_and_jacobian_<F>_batch against pose_and_jacobian_<F>, both outputs.
template <int dof, class Batch, class Scalar>
void check_pose_and_jacobian_batch(const std::string& name, Batch batch, Scalar scalar) {
    std::mt19937 rng(12);
    for (const std::size_t count : counts) {
        const auto q = random_configurations<dof>(count, rng);
        using Jacobian = Eigen::Matrix<double, 6, dof>;
        std::vector<Eigen::Matrix4d> H(count + 1, Eigen::Matrix4d::Constant(-7.0));
        std::vector<Jacobian> J(count + 1, Jacobian::Constant(-7.0));
        batch(q.data(), H.data(), J.data(), count);
        st::Worst worst;
        for (std::size_t i = 0; i < count; ++i) {
            Eigen::Matrix4d h;
            Jacobian j;
            scalar(q[i], h, j);
            worst.update(std::max(st::relative_deviation(H[i], h), st::relative_deviation(J[i], j)), name, q[i]);
        }
        CHECK(H[count] == Eigen::Matrix4d::Constant(-7.0));
        CHECK(J[count] == Jacobian::Constant(-7.0));
        kingen::kernel_tests::report(name + "_batch, " + std::to_string(count) + " configurations", worst, st::tolerance);
    }
}

}  // namespace

TEST_CASE("detail::SinCos: within 1 ulp of sin and cos, and within 4e-16 of std::sin and std::cos", "[simd]") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(-20.0, 20.0);
    double worst_ulps = 0, worst_difference = 0;
    for (int n = 0; n < 20000; ++n) {
        std::array<double, 7> a;
        for (double& x : a) x = angle(rng);
        const ur5_simd::detail::SinCos<double, 7> trig(a);
        for (int i = 0; i < 7; ++i) {
            worst_ulps = std::max({worst_ulps, ulps(trig.s[i], sinl(a[i])), ulps(trig.c[i], cosl(a[i]))});
            worst_difference = std::max({worst_difference, std::fabs(trig.s[i] - std::sin(a[i])),
                                         std::fabs(trig.c[i] - std::cos(a[i]))});
        }
    }
    WARN("SinCos, " << ur5_simd::detail::Batch::size << " lanes: " << worst_ulps << " ulp, " << worst_difference
                    << " from std");
    CHECK(worst_ulps <= 1.0);
    CHECK(worst_difference <= 4e-16);
}

TEST_CASE("UR5 and Panda _batch functions equal the scalar kernels for any count", "[simd][batch]") {
    check_pose_batch<6>("pose_tool0", [](auto... a) { ur5_simd::pose_tool0_batch(a...); },
                        [](const auto& q) { return ur5::pose_tool0(q); });
    check_pose_and_jacobian_batch<6>("pose_and_jacobian_tool0",
                                     [](auto... a) { ur5_simd::pose_and_jacobian_tool0_batch(a...); },
                                     [](auto&&... a) { ur5::pose_and_jacobian_tool0(a...); });
    check_pose_batch<7>("pose_flange", [](auto... a) { panda_simd::pose_flange_batch(a...); },
                        [](const auto& q) { return panda::pose_flange(q); });
    check_pose_and_jacobian_batch<7>("pose_and_jacobian_flange",
                                     [](auto... a) { panda_simd::pose_and_jacobian_flange_batch(a...); },
                                     [](auto&&... a) { panda::pose_and_jacobian_flange(a...); });
}
