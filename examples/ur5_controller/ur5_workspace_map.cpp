// A planning-style workload on kernels generated with --simd (NAME ur5_simd SIMD in CMakeLists.txt): the
// manipulability sqrt(det(J J^T)) of the UR5 over 100,000 random configurations, evaluated by the batch function
// pose_and_jacobian_tool0_batch (SIMD across configurations), binned by the tool's distance from the base
// axis. Checks every 97th configuration against the scalar kernel of the same spec and exits 1 on a
// deviation above 1e-14.
#include "ur5.hpp"
#include "ur5_simd.hpp"

#include <Eigen/Core>
#include <Eigen/LU>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

int main() {
    constexpr std::size_t count = 100000;
    using Joints = Eigen::Matrix<double, ur5_simd::dof, 1>;
    using Jacobian = Eigen::Matrix<double, 6, ur5_simd::dof>;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> angle(-EIGEN_PI, EIGEN_PI);
    std::vector<Joints> q(count);
    for (Joints& x : q) x = Joints::NullaryExpr([&] { return angle(rng); });

    // Zero-filled, so that the timing below does not include the first touch of fresh pages.
    std::vector<Eigen::Matrix4d> H(count, Eigen::Matrix4d::Zero());
    std::vector<Jacobian> J(count, Jacobian::Zero());
    const auto start = std::chrono::steady_clock::now();
    ur5_simd::pose_and_jacobian_tool0_batch(q.data(), H.data(), J.data(), count);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    double worst = 0;
    for (std::size_t i = 0; i < count; i += 97) {
        Eigen::Matrix4d h;
        Jacobian j;
        ur5::pose_and_jacobian_tool0(q[i], h, j);
        worst = std::max({worst, (h - H[i]).cwiseAbs().maxCoeff(), (j - J[i]).cwiseAbs().maxCoeff()});
    }

    // Mean manipulability per 10 cm of radial reach.
    std::array<double, 10> sum{}, n{};
    for (std::size_t i = 0; i < count; ++i) {
        const double reach = H[i].block<2, 1>(0, 3).norm();
        const auto bin = std::min<std::size_t>(sum.size() - 1, static_cast<std::size_t>(reach / 0.1));
        sum[bin] += std::sqrt(std::max(0.0, (J[i] * J[i].transpose()).determinant()));
        n[bin] += 1;
    }
    std::printf("%zu configurations in %.1f ms (%.1f M/s, %zu per batch), max deviation from the scalar kernel %.1e\n",
                count, 1e3 * seconds, count / seconds / 1e6, ur5_simd::detail::Batch::size, worst);
    std::printf("reach [m]    mean sqrt(det(J J^T))\n");
    for (std::size_t b = 0; b < sum.size(); ++b)
        if (n[b] > 0) std::printf("%.1f-%.1f      %.5f\n", 0.1 * b, 0.1 * (b + 1), sum[b] / n[b]);
    return worst <= 1e-14 ? 0 : 1;
}
