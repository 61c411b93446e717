// callgrind_driver KERNEL CALLS: calls one bench/ contender CALLS times over the configuration table, then prints
// how many configurations one call evaluates; for scripts/bench_callgrind.sh, which counts instructions at two
// call counts and takes the difference.
// KERNEL is baseline (the loop alone) or ur5_ or panda_ followed by floor, pose, pose_and_jacobian, simd_pose,
// simd_pose_and_jacobian, batch_pose_and_jacobian (kb::batch configurations per call), kdl_pose, kdl_jacobian,
// runtime_pose or runtime_jacobian.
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

template <class Robot>
bool run_robot(const std::string& kernel, const std::string& robot, long calls, kb::Fixture<Robot::dof>& f) {
    kb::Outputs<Robot::dof> o;
    // The contenders are called inline, as in bench_kernels, so that each loop is compiled as the benchmark's is.
    const auto inlined = [&](auto contender) { run(calls, f, o, contender); };
    const std::string k = kernel.substr(0, robot.size() + 1) == robot + "_" ? kernel.substr(robot.size() + 1) : "";
    if (kernel == "baseline") inlined([](auto&, auto&, int) {});
    else if (k == "floor") inlined([](auto& f, auto& o, int i) { kb::sincos_floor(f, o, i); });
    else if (k == "pose") inlined([](auto& f, auto& o, int i) { Robot::pose(f, o, i); });
    else if (k == "pose_and_jacobian") inlined([](auto& f, auto& o, int i) { Robot::pose_and_jacobian(f, o, i); });
    else if (k == "simd_pose") inlined([](auto& f, auto& o, int i) { Robot::simd_pose(f, o, i); });
    else if (k == "simd_pose_and_jacobian") inlined([](auto& f, auto& o, int i) { Robot::simd_pose_and_jacobian(f, o, i); });
    else if (k == "batch_pose_and_jacobian") inlined([](auto& f, auto& o, int i) { Robot::batch_pose_and_jacobian(f, o, i); });
    else if (k == "kdl_pose") inlined([](auto& f, auto& o, int i) { kb::kdl_pose(f, o, i); });
    else if (k == "kdl_jacobian") inlined([](auto& f, auto& o, int i) { kb::kdl_jacobian(f, o, i); });
    else if (k == "runtime_pose") inlined([](auto& f, auto& o, int i) { kb::runtime_pose(f, o, i); });
    else if (k == "runtime_jacobian") inlined([](auto& f, auto& o, int i) { kb::runtime_pose_and_jacobian(f, o, i); });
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
    if (!run_robot<kb::Ur5>(kernel, "ur5", calls, ur5) && !run_robot<kb::Panda>(kernel, "panda", calls, panda)) {
        std::fprintf(stderr, "unknown kernel %s\n", kernel.c_str());
        return 2;
    }
    // For the script: how many configurations one call evaluates.
    std::printf("%d\n", kernel.find("batch_") != std::string::npos ? kb::batch : 1);
    return 0;
}
