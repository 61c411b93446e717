// callgrind_driver KERNEL CALLS: calls one bench/ contender CALLS times over the configuration table, then prints
// how many configurations one call evaluates; for scripts/bench_callgrind.sh, which counts instructions at two
// call counts and takes the difference.
// KERNEL is baseline (the loop alone) or ur5_ or panda_ followed by a contender of kb::for_each_contender;
// `callgrind_driver --list 0` lists them.
#include "bench_support.hpp"
#include "callgrind_main.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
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

// Runs robot_<contender> if that is `kernel`, and returns the configurations per call, else 0; with kernel
// "--list", prints every robot_<contender> instead.
template <class Robot>
int run_robot(const std::string& kernel, const std::string& robot, long calls, kb::Fixture<Robot::dof>& f) {
    kb::Outputs<Robot::dof> o;
    int found = 0;
    // The contenders are called inline, as in bench_kernels, so that each loop is compiled as the benchmark's is.
    kb::for_each_contender<Robot>([&](const std::string& name, auto contender, int configurations) {
        if (kernel == "--list") std::printf("%s_%s\n", robot.c_str(), name.c_str());
        if (kernel != robot + "_" + name) return;
        run(calls, f, o, contender);
        found = configurations;
    });
    return found;
}

}  // namespace

int main(int argc, char** argv) {
    return kb::callgrind_main(argc, argv, [](const std::string& kernel, long calls) {
        kb::Fixture<6> ur5(kingen::kernel_tests::ur5_dh_chain(), KINGEN_SPECS_DIR "/ur5.yaml", "tool0", 1);
        kb::Fixture<7> panda(kingen::kernel_tests::panda_dh_chain(), KINGEN_SPECS_DIR "/panda.yaml", "flange", 2);
        if (kernel == "baseline") {
            kb::Outputs<6> o;
            run(calls, ur5, o, [](auto&, auto&, int) {});
            return 1;
        }
        const int ur5_configurations = run_robot<kb::Ur5>(kernel, "ur5", calls, ur5);  // UR5 first in --list
        return std::max(ur5_configurations, run_robot<kb::Panda>(kernel, "panda", calls, panda));
    });
}
