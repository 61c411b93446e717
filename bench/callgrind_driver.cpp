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

// Calls contender(f, o, i) over the configuration table, `calls` times; the stores into o stay observable.
template <int N, class Contender>
void run(long calls, kb::Fixture<N>& f, kb::Outputs<N>& o, Contender contender) {
    benchmark::DoNotOptimize(&o);
    int i = 0;
    for (long n = 0; n < calls; ++n) {
        contender(f, o, i);
        benchmark::ClobberMemory();
        i = (i + 1) & (kb::table_size - 1);
    }
}

template <int N, auto pose, auto both>
bool run_robot(const std::string& kernel, const std::string& robot, long calls, kb::Fixture<N>& f) {
    kb::Outputs<N> o;
    // The contenders are called inline, as in bench_kernels, so that each loop is compiled as the benchmark's is.
    const auto inlined = [&](auto contender) { run(calls, f, o, contender); };
    if (kernel == robot + "_floor") inlined([](auto& f, auto& o, int i) { kb::sincos_floor(f, o, i); });
    else if (kernel == robot + "_pose") inlined([](auto& f, auto& o, int i) { pose(f, o, i); });
    else if (kernel == robot + "_pose_and_jacobian") inlined([](auto& f, auto& o, int i) { both(f, o, i); });
    else if (kernel == robot + "_kdl_pose") inlined([](auto& f, auto& o, int i) { kb::kdl_pose(f, o, i); });
    else if (kernel == robot + "_kdl_jacobian") inlined([](auto& f, auto& o, int i) { kb::kdl_jacobian(f, o, i); });
    else if (kernel == robot + "_runtime_pose") inlined([](auto& f, auto& o, int i) { kb::runtime_pose(f, o, i); });
    else if (kernel == robot + "_runtime_jacobian")
        inlined([](auto& f, auto& o, int i) { kb::runtime_pose_and_jacobian(f, o, i); });
    else if (kernel == "baseline") inlined([](auto&, auto&, int) {});
    else return false;
    return true;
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
    if (!run_robot<6, kb::ur5_pose, kb::ur5_pose_and_jacobian>(kernel, "ur5", calls, ur5) &&
        !run_robot<7, kb::panda_pose, kb::panda_pose_and_jacobian>(kernel, "panda", calls, panda)) {
        std::fprintf(stderr, "unknown kernel %s\n", kernel.c_str());
        return 2;
    }
    return 0;
}
