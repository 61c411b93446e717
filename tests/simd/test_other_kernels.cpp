// The --simd kernels that no generated table lists, against the scalar ones: the UR5's orientation kernels (whose
// last angle takes sin/cos of an atan2 result, outside the vector call) and the four-bar's closure kernels.
#include "four_bar.hpp"
#include "four_bar_simd.hpp"
#include "ur5.hpp"
#include "ur5_simd.hpp"

#include "simd_checker.hpp"

#include <catch2/catch.hpp>

#include <random>
#include <string>

namespace {

namespace st = kingen::simd_tests;

// simd(q) against scalar(q) at seeded random configurations q in [-2 pi, 2 pi]^dof.
template <int dof, class Simd, class Scalar>
void check(const std::string& name, Simd simd, Scalar scalar) {
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> angle(-2 * EIGEN_PI, 2 * EIGEN_PI);
    st::Worst worst;
    for (int n = 0; n < st::configurations; ++n) {
        const Eigen::VectorXd at = Eigen::VectorXd::NullaryExpr(dof, [&] { return angle(rng); });
        const Eigen::Matrix<double, dof, 1> q = at;
        worst.update(st::relative_deviation(simd(q), scalar(q)), name, at);
    }
    kingen::kernel_tests::report(name + " --simd vs scalar (relative)", worst, st::tolerance);
}

}  // namespace

TEST_CASE("UR5 --simd orientation kernels equal the scalar ones", "[simd]") {
    check<6>("orientation_tool0_xyz", [](const auto& q) { return ur5_simd::orientation_tool0_xyz(q); },
             [](const auto& q) { return ur5::orientation_tool0_xyz(q); });
    check<6>("orientation_tool0_quaternion", [](const auto& q) { return ur5_simd::orientation_tool0_quaternion(q); },
             [](const auto& q) { return ur5::orientation_tool0_quaternion(q); });
}

TEST_CASE("four-bar --simd closure kernels equal the scalar ones", "[simd][loops]") {
    const Eigen::Matrix<double, four_bar::dof, 1> qdot(0.3, -0.7, 0.5);
    check<3>("constraints", [](const auto& q) { return four_bar_simd::constraints(q); },
             [](const auto& q) { return four_bar::constraints(q); });
    check<3>("constraint_jacobian", [](const auto& q) { return four_bar_simd::constraint_jacobian(q); },
             [](const auto& q) { return four_bar::constraint_jacobian(q); });
    check<3>("constraint_bias", [&](const auto& q) { return four_bar_simd::constraint_bias(q, qdot); },
             [&](const auto& q) { return four_bar::constraint_bias(q, qdot); });
}
