// callgrind_driver KERNEL CALLS: calls one bench/ contender CALLS times over the configuration table, for
// scripts/bench_callgrind.sh, which counts instructions at two call counts and takes the difference.
// KERNEL is one of baseline (the loop alone), ur5_floor, ur5_pose, ur5_pose_and_jacobian, ur5_kdl_pose,
// ur5_kdl_jacobian, ur5_runtime_pose, ur5_runtime_jacobian, and the same with panda_.
#include "bench_support.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace kb = kingen::bench;

namespace {

template <class Body>
double run(long calls, Body body) {
    double sum = 0;
    int i = 0;
    for (long n = 0; n < calls; ++n) {
        sum += body(i);
        i = (i + 1) & (kb::table_size - 1);
        benchmark::DoNotOptimize(sum);
    }
    return sum;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s KERNEL CALLS\n", argv[0]);
        return 2;
    }
    const std::string kernel = argv[1];
    const long calls = std::atol(argv[2]);
    kb::Fixture<6> ur5(kb::ur5_chain(), KINGEN_SPECS_DIR "/ur5.yaml", "tool0", 1);
    kb::Fixture<7> panda(kb::panda_chain(), KINGEN_SPECS_DIR "/panda.yaml", "flange", 2);
    double sum = 0;
    // The contenders are called inline, as in bench_kernels, so that each loop is compiled as the benchmark's is.
    if (kernel == "baseline") sum = run(calls, [&](int i) { return ur5.q[i][0]; });
    else if (kernel == "ur5_floor") sum = run(calls, [&](int i) { return kb::sincos_floor<6>(ur5.q[i]); });
    else if (kernel == "ur5_pose") sum = run(calls, [&](int i) { return kb::ur5_pose(ur5.q[i]); });
    else if (kernel == "ur5_pose_and_jacobian") sum = run(calls, [&](int i) { return kb::ur5_pose_and_jacobian(ur5.q[i]); });
    else if (kernel == "ur5_kdl_pose") sum = run(calls, [&](int i) { return kb::kdl_pose<6>(ur5, i); });
    else if (kernel == "ur5_kdl_jacobian") sum = run(calls, [&](int i) { return kb::kdl_jacobian<6>(ur5, i); });
    else if (kernel == "ur5_runtime_pose") sum = run(calls, [&](int i) { return kb::runtime_pose<6>(ur5, i); });
    else if (kernel == "ur5_runtime_jacobian") sum = run(calls, [&](int i) { return kb::runtime_pose_and_jacobian<6>(ur5, i); });
    else if (kernel == "panda_floor") sum = run(calls, [&](int i) { return kb::sincos_floor<7>(panda.q[i]); });
    else if (kernel == "panda_pose") sum = run(calls, [&](int i) { return kb::panda_pose(panda.q[i]); });
    else if (kernel == "panda_pose_and_jacobian") sum = run(calls, [&](int i) { return kb::panda_pose_and_jacobian(panda.q[i]); });
    else if (kernel == "panda_kdl_pose") sum = run(calls, [&](int i) { return kb::kdl_pose<7>(panda, i); });
    else if (kernel == "panda_kdl_jacobian") sum = run(calls, [&](int i) { return kb::kdl_jacobian<7>(panda, i); });
    else if (kernel == "panda_runtime_pose") sum = run(calls, [&](int i) { return kb::runtime_pose<7>(panda, i); });
    else if (kernel == "panda_runtime_jacobian") sum = run(calls, [&](int i) { return kb::runtime_pose_and_jacobian<7>(panda, i); });
    else {
        std::fprintf(stderr, "unknown kernel %s\n", kernel.c_str());
        return 2;
    }
    std::printf("%.17g\n", sum);
    return 0;
}
