// Times the generated UR5 and Panda kernels against KDL, kingen's runtime and the n × sincos floor, then prints
// each time as a ratio to the floor measured in the same run. Built by CMake, never run by the test suite.
#include "bench_support.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>

namespace kb = kingen::bench;

namespace {

kb::Fixture<6>& ur5_fixture() {
    static kb::Fixture<6> f(kb::ur5_chain(), KINGEN_SPECS_DIR "/ur5.yaml", "tool0", 1);
    return f;
}
kb::Fixture<7>& panda_fixture() {
    static kb::Fixture<7> f(kb::panda_chain(), KINGEN_SPECS_DIR "/panda.yaml", "flange", 2);
    return f;
}

// Calls `body(i)` on configuration i = 0, 1, ..., 1023, 0, ... and keeps the sum of its results alive.
template <class Body>
void cycle(benchmark::State& state, Body body) {
    double sum = 0;
    int i = 0;
    for (auto _ : state) {
        sum += body(i);
        i = (i + 1) & (kb::table_size - 1);
        benchmark::DoNotOptimize(sum);
    }
}

template <int n>
void fixture_benchmarks(const std::string& robot, kb::Fixture<n>& (*fixture)(),
                        double (*pose)(const Eigen::Matrix<double, n, 1>&), double (*both)(const Eigen::Matrix<double, n, 1>&)) {
    benchmark::RegisterBenchmark((robot + "/sincos_floor").c_str(), [fixture](benchmark::State& s) {
        auto& f = fixture();
        cycle(s, [&](int i) { return kb::sincos_floor<n>(f.q[i]); });
    });
    benchmark::RegisterBenchmark((robot + "/generated_pose").c_str(), [fixture, pose](benchmark::State& s) {
        auto& f = fixture();
        cycle(s, [&](int i) { return pose(f.q[i]); });
    });
    benchmark::RegisterBenchmark((robot + "/generated_pose_and_jacobian").c_str(), [fixture, both](benchmark::State& s) {
        auto& f = fixture();
        cycle(s, [&](int i) { return both(f.q[i]); });
    });
    benchmark::RegisterBenchmark((robot + "/kdl_JntToCart").c_str(), [fixture](benchmark::State& s) {
        auto& f = fixture();
        cycle(s, [&](int i) { return kb::kdl_pose<n>(f, i); });
    });
    benchmark::RegisterBenchmark((robot + "/kdl_JntToJac").c_str(), [fixture](benchmark::State& s) {
        auto& f = fixture();
        cycle(s, [&](int i) { return kb::kdl_jacobian<n>(f, i); });
    });
    benchmark::RegisterBenchmark((robot + "/runtime_forward_kinematics").c_str(), [fixture](benchmark::State& s) {
        auto& f = fixture();
        cycle(s, [&](int i) { return kb::runtime_pose<n>(f, i); });
    });
    benchmark::RegisterBenchmark((robot + "/runtime_frame_jacobian").c_str(), [fixture](benchmark::State& s) {
        auto& f = fixture();
        cycle(s, [&](int i) { return kb::runtime_pose_and_jacobian<n>(f, i); });
    });
}

// The console output, plus each benchmark's CPU time kept for the ratio table.
class RatioReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& r : runs)
            if (r.run_type == Run::RT_Iteration || r.aggregate_name == "median")
                times_[r.run_name.function_name] = r.GetAdjustedCPUTime();
        for (const Run& r : runs)
            if (std::find(order_.begin(), order_.end(), r.run_name.function_name) == order_.end())
                order_.push_back(r.run_name.function_name);
    }
    void print_ratios() const {
        std::printf("\n%-40s %10s %8s\n", "benchmark", "ns", "/floor");
        for (const std::string& name : order_) {
            const std::string robot = name.substr(0, name.find('/'));
            const auto floor = times_.find(robot + "/sincos_floor");
            const double t = times_.at(name);
            std::printf("%-40s %10.1f %8.2f\n", name.c_str(), t, floor == times_.end() ? 0.0 : t / floor->second);
        }
    }

private:
    std::map<std::string, double> times_;
    std::vector<std::string> order_;
};

}  // namespace

int main(int argc, char** argv) {
    fixture_benchmarks("ur5", &ur5_fixture, &kb::ur5_pose, &kb::ur5_pose_and_jacobian);
    fixture_benchmarks("panda", &panda_fixture, &kb::panda_pose, &kb::panda_pose_and_jacobian);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.print_ratios();
    benchmark::Shutdown();
    return 0;
}
