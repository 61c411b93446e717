// kingen_batch_timer [N] [REPEATS]: the C++ side of bench/python_batch.py. Times the UR5's
// pose_and_jacobian_tool0_batch (--simd) over N random configurations (default 100000), and the scalar
// pose_and_jacobian_tool0 on each, writing into buffers allocated once, as C++ code calls them; prints the best of
// REPEATS runs (default 20) in ns per configuration. The batch function runs twice: on std::vector, and on memory
// advised to the kernel as huge pages (MADV_HUGEPAGE), as NumPy allocates its arrays of 4 MB and more on Linux,
// which spares the TLB misses of N configurations' 4 kB pages.
#include "ur5.hpp"
#include "ur5_simd.hpp"

#include <Eigen/Core>

#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <random>
#include <vector>

namespace {

// The best time of `repeats` runs of f, in ns per configuration.
template <class F>
double best(int repeats, std::size_t n, F&& f) {
    double out = std::numeric_limits<double>::infinity();
    for (int r = 0; r < repeats; ++r) {
        const auto begin = std::chrono::steady_clock::now();
        f();
        const std::chrono::duration<double, std::nano> took = std::chrono::steady_clock::now() - begin;
        out = std::min(out, took.count() / static_cast<double>(n));
    }
    return out;
}

// n default-constructed T in memory aligned to 2 MB and advised as huge pages.
template <class T>
struct HugePages {
    static constexpr std::size_t page = std::size_t(1) << 21;
    std::size_t n;
    T* data;
    explicit HugePages(std::size_t count)
        : n(count), data(static_cast<T*>(std::aligned_alloc(page, (count * sizeof(T) + page - 1) / page * page))) {
        ::madvise(data, (n * sizeof(T) + page - 1) / page * page, MADV_HUGEPAGE);
        std::uninitialized_default_construct_n(data, n);
    }
    ~HugePages() { std::free(data); }
    HugePages(const HugePages&) = delete;
    HugePages& operator=(const HugePages&) = delete;
};

}  // namespace

int main(int argc, char** argv) {
    const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 100000;
    const int repeats = argc > 2 ? std::atoi(argv[2]) : 20;
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> angle(-EIGEN_PI, EIGEN_PI);
    std::vector<Eigen::Matrix<double, 6, 1>> q(n);
    for (auto& x : q)
        for (int j = 0; j < 6; ++j) x[j] = angle(rng);
    std::vector<Eigen::Matrix4d> H(n);
    std::vector<Eigen::Matrix<double, 6, 6>> J(n);
    const double batch = best(repeats, n, [&] { ur5_simd::pose_and_jacobian_tool0_batch(q.data(), H.data(), J.data(), n); });
    HugePages<Eigen::Matrix<double, 6, 1>> q_huge(n);
    std::copy(q.begin(), q.end(), q_huge.data);
    HugePages<Eigen::Matrix4d> H_huge(n);
    HugePages<Eigen::Matrix<double, 6, 6>> J_huge(n);
    const double huge = best(repeats, n, [&] {
        ur5_simd::pose_and_jacobian_tool0_batch(q_huge.data, H_huge.data, J_huge.data, n);
    });
    const double scalar = best(repeats, n, [&] {
        for (std::size_t i = 0; i < n; ++i) ur5::pose_and_jacobian_tool0(q[i], H[i], J[i]);
    });
    // Read the results, so that no run is optimised away.
    double sum = 0;
    for (std::size_t i = 0; i < n; i += 997) sum += H[i](0, 3) + J[i](5, 5) - H_huge.data[i](0, 3) - J_huge.data[i](5, 5);
    std::printf("batch_pose_and_jacobian %.2f ns/config\nbatch_pose_and_jacobian_huge_pages %.2f ns/config\n"
                "scalar_pose_and_jacobian %.2f ns/config\nchecksum %.6f\n",
                batch, huge, scalar, sum);
    return 0;
}
