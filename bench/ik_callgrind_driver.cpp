// ik_callgrind_driver KERNEL CALLS: calls one IK contender CALLS times over bench/ik_targets.hpp's targets; for
// scripts/bench_callgrind.sh, which counts instructions at two call counts and takes the difference.
// KERNEL is baseline (the loop alone), or a robot of tests/ik/ik_robots.hpp followed by _floor or _closed_form (room
// for one solution per branch); `ik_callgrind_driver --list 0` lists them. Prints 1: one solve per call.
#include "callgrind_main.hpp"
#include "ik_targets.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <tuple>

namespace kb = kingen::bench;

namespace {

// Calls contender(i) over the targets, `calls` times.
template <class Contender>
void run(long calls, Contender contender) {
    int i = 0;
    for (long n = 0; n < calls; ++n) {
        contender(i);
        benchmark::ClobberMemory();
        i = i + 1 == kb::ik_targets ? 0 : i + 1;
    }
}

// Runs Robot's contender if it is `kernel` and returns true; with kernel "--list", prints them instead.
template <class Robot>
bool run_robot(const std::string& kernel, long calls) {
    const std::string floor = std::string(Robot::name) + "_floor", closed_form = std::string(Robot::name) + "_closed_form";
    if (kernel == "--list") std::printf("%s\n%s\n", floor.c_str(), closed_form.c_str());
    if (kernel != floor && kernel != closed_form) return false;
    const auto& t = kb::IkTargets<Robot>::get();
    if (kernel == floor) {
        kb::IkFloor<Robot> f;
        run(calls, [&](int i) { f(t, i); });
    } else {
        kb::IkSolve<Robot, Robot::branches> solve;
        run(calls, [&](int i) { benchmark::DoNotOptimize(solve(t, i)); });
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    return kb::callgrind_main(argc, argv, [](const std::string& kernel, long calls) {
        if (kernel == "baseline") {
            run(calls, [](int) {});
            return 1;
        }
        const bool found = std::apply([&](auto... robot) { return (run_robot<decltype(robot)>(kernel, calls) | ...); },
                                      kingen::ik_test::Robots{});
        return found ? 1 : 0;  // one solve per call
    });
}
