// Times the generated UR5 and Panda kernels against KDL, kingen's runtime and the n × sincos floor, then prints
// each time as a ratio to the floor measured in the same run. Built by CMake, never run by the test suite.
#include "bench_support.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace kb = kingen::bench;

namespace {

kb::Fixture<6>& ur5_fixture() {
    static kb::Fixture<6> f(kingen::kernel_tests::ur5_dh_chain(), KINGEN_SPECS_DIR "/ur5.yaml", "tool0", 1);
    return f;
}
kb::Fixture<7>& panda_fixture() {
    static kb::Fixture<7> f(kingen::kernel_tests::panda_dh_chain(), KINGEN_SPECS_DIR "/panda.yaml", "flange", 2);
    return f;
}

// Calls contender(f, o, i) on configuration i = 0, 1, ..., 1023, 0, ...; the stores into o stay observable.
template <int n, class Contender>
void cycle(benchmark::State& state, kb::Fixture<n>& f, Contender contender) {
    kb::Outputs<n> o;
    benchmark::DoNotOptimize(&o);
    int i = 0;
    for (auto _ : state) {
        contender(f, o, i);
        benchmark::ClobberMemory();
        i = (i + 1) & (kb::table_size - 1);
    }
}

// The benchmarks' names in registration order, for the ratio table (runs may be interleaved).
std::vector<std::string>& registered() {
    static std::vector<std::string> names;
    return names;
}

template <class Robot>
void fixture_benchmarks(const std::string& robot, kb::Fixture<Robot::dof>& (*fixture)()) {
    kb::for_each_contender<Robot>([&](const std::string& name, auto contender, int configurations) {
        registered().push_back(robot + "/" + name);
        benchmark::RegisterBenchmark((robot + "/" + name).c_str(), [fixture, contender, configurations](benchmark::State& s) {
            cycle(s, fixture(), contender);
            s.counters["configurations"] = configurations;  // per iteration
        });
    });
}

// The console output, plus each benchmark's CPU time per configuration kept for the ratio table.
class RatioReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& r : runs)
            if (r.run_type == Run::RT_Iteration || r.aggregate_name == "median") {
                const auto c = r.counters.find("configurations");
                times_[r.run_name.function_name] = r.GetAdjustedCPUTime() / (c == r.counters.end() ? 1.0 : c->second.value);
            }
    }
    // Per configuration: a batch call's time is divided by its configurations.
    void print_ratios() const {
        std::printf("\n%-40s %12s %8s %16s\n", "benchmark", "ns/config", "/floor", "Mconfigs/s/core");
        for (const std::string& name : registered()) {
            if (!times_.count(name)) continue;  // filtered out
            const std::string robot = name.substr(0, name.find('/'));
            const auto floor = times_.find(robot + "/floor");
            const double t = times_.at(name);
            std::printf("%-40s %12.1f %8.2f %16.2f\n", name.c_str(), t, floor == times_.end() ? 0.0 : t / floor->second,
                        1e3 / t);
        }
    }

private:
    std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char** argv) {
    fixture_benchmarks<kb::Ur5>("ur5", &ur5_fixture);
    fixture_benchmarks<kb::Panda>("panda", &panda_fixture);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.print_ratios();
    benchmark::Shutdown();
    return 0;
}
