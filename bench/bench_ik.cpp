// Times the closed-form IK kernels of tests/ik/ik_robots.hpp (scalar double) on random reachable targets: with room
// for one solution per branch and for every 2*pi variant, against the floor (the kernel's sqrt, atan2 and sincos
// calls alone, Robot::calls) and kingen's numeric IK (kingen/rt/ik.hpp) on the same targets, from one start and with
// restarts; then prints each time per solve as a ratio to the floor. Counters: solutions per solve, the numeric IK's
// success rate. Built by CMake, never run by the test suite.
#include "ik_targets.hpp"
#include "ratio_reporter.hpp"

#include "kingen/rt/ik.hpp"

#include <benchmark/benchmark.h>

#include <cstddef>
#include <string>
#include <tuple>

namespace kb = kingen::bench;
namespace ik = kingen::ik_test;

namespace {

constexpr int restarts = 100;  // as tests/ik/test_ik_generated.cpp gives the numeric IK

// Calls solve(target) on target 0, 1, ..., kb::ik_targets - 1, 0, ...
template <class Solve>
void cycle(benchmark::State& state, Solve solve) {
    int i = 0;
    for (auto _ : state) {
        solve(i);
        benchmark::ClobberMemory();
        i = i + 1 == kb::ik_targets ? 0 : i + 1;
    }
}

// With room for N solutions: Robot::branches (one per branch, the "all eight solutions" of a 6R arm) or
// Robot::max_solutions (room for every 2*pi variant the limits allow: 3888 for the UR5's +-2*pi limits, of which
// about 230 are written on average).
template <class Robot, std::size_t N>
void closed_form(benchmark::State& state) {
    const auto& t = kb::IkTargets<Robot>::get();
    kb::IkSolve<Robot, N> solve;
    long solutions = 0;
    cycle(state, [&](int i) { solutions += solve(t, i); });
    state.counters["solutions"] = benchmark::Counter(double(solutions), benchmark::Counter::kAvgIterations);
}

template <class Robot>
void floor_calls(benchmark::State& state) {
    const auto& t = kb::IkTargets<Robot>::get();
    kb::IkFloor<Robot> floor;
    cycle(state, [&](int i) { floor(t, i); });
}

// kingen's numeric IK from IkTargets::start (with restarts drawn within the limits): the pose, or the position where
// the kernel reads only that.
template <class Robot>
void numeric(benchmark::State& state, int restart_count) {
    const auto& t = kb::IkTargets<Robot>::get();
    const auto limits = Robot::limits();
    kingen::rt::IkOptions options;
    options.restarts = restart_count;
    const auto kernel = [](const ik::Q<Robot>& q, Eigen::Matrix4d& H, Eigen::Matrix<double, 6, Robot::dof>& J) {
        Robot::pose_and_jacobian(q, H, J);
    };
    long converged = 0;
    cycle(state, [&](int i) {
        const auto result =
            Robot::target == ik::Target::position
                ? kingen::rt::solve_position_ik(kernel, Eigen::Vector3d(t.H[i].template topRightCorner<3, 1>()), t.start[i],
                                                limits, options)
                : kingen::rt::solve_pose_ik(kernel, t.H[i], t.start[i], limits, options);
        benchmark::DoNotOptimize(result.q);
        converged += result.status == kingen::rt::IkStatus::converged;
    });
    state.counters["success"] = benchmark::Counter(double(converged), benchmark::Counter::kAvgIterations);
}

template <class Robot>
void register_robot() {
    const std::string robot = Robot::name;
    const auto add = [&](const std::string& name, auto benchmark) {
        kb::registered().push_back(robot + "/" + name);
        benchmark::RegisterBenchmark((robot + "/" + name).c_str(), benchmark);
    };
    add("floor", floor_calls<Robot>);
    add("closed_form", closed_form<Robot, Robot::branches>);
    add("closed_form_variants", closed_form<Robot, Robot::max_solutions>);
    add("numeric_one_start", [](benchmark::State& s) { numeric<Robot>(s, 0); });
    add("numeric_restarts", [](benchmark::State& s) { numeric<Robot>(s, restarts); });
}

}  // namespace

int main(int argc, char** argv) {
    std::apply([](auto... robot) { (register_robot<decltype(robot)>(), ...); }, ik::Robots{});
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    kb::RatioReporter reporter("solve", "");
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.print_ratios();
    benchmark::Shutdown();
    return 0;
}
