// What bench/bench_ik.cpp times and bench/ik_callgrind_driver.cpp counts, on the robots of tests/ik/ik_robots.hpp:
// random reachable targets, and the floor (a solve's sqrt, atan2 and sincos calls alone, Robot::calls).
#pragma once

#include "ik_robots.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace kingen::bench {

namespace ik = kingen::ik_test;

constexpr int ik_targets = 1000;

// Poses of random configurations within the limits, their free joints, a random start for the numeric IK each,
// and the floor's operands.
template <class Robot>
struct IkTargets {
    std::vector<Eigen::Matrix4d> H;
    std::vector<ik::Free<Robot>> free;
    std::vector<ik::Q<Robot>> start;
    std::vector<double> angle, unit;  // in [-pi, pi] and [0, 1], two per target

    IkTargets() {
        std::mt19937 engine(21);
        std::uniform_real_distribution<double> a(-ik::pi, ik::pi), u(0, 1);
        for (int i = 0; i < ik_targets; ++i) {
            const ik::Q<Robot> q = ik::random_configuration<Robot>(engine);
            H.push_back(Robot::pose(q));
            free.push_back(ik::free_values<Robot>(q));
            start.push_back(ik::random_configuration<Robot>(engine));
            for (int k = 0; k < 2; ++k) angle.push_back(a(engine)), unit.push_back(u(engine));
        }
    }

    static const IkTargets& get() {
        static const IkTargets t;
        return t;
    }
};

// Robot::calls independent calls on operands that vary with target i, each result stored.
template <class Robot>
class IkFloor {
public:
    IkFloor() {
        benchmark::DoNotOptimize(&roots_);
        benchmark::DoNotOptimize(&angles_);
        benchmark::DoNotOptimize(&sines_);
        benchmark::DoNotOptimize(&cosines_);
    }

    void operator()(const IkTargets<Robot>& t, int i) {
        const double* a = &t.angle[2 * i];
        const double* u = &t.unit[2 * i];
        for (int k = 0; k < calls.sqrt; ++k) roots_[k] = std::sqrt(u[k & 1] + k);
        for (int k = 0; k < calls.atan2; ++k) angles_[k] = std::atan2(u[k & 1] - 0.5, u[~k & 1] + k);
        for (int k = 0; k < calls.sincos; ++k) {
            const double x = a[k & 1] + k;  // one argument, so that GCC fuses the pair into one sincos call
            sines_[k] = std::sin(x);
            cosines_[k] = std::cos(x);
        }
    }

private:
    static constexpr ik::Calls calls = Robot::calls;
    std::array<double, std::max(calls.sqrt, 1)> roots_;
    std::array<double, std::max(calls.atan2, 1)> angles_;
    std::array<double, std::max(calls.sincos, 1)> sines_, cosines_;
};

// Robot::ik on target i with room for N solutions; returns how many it wrote.
template <class Robot, std::size_t N>
class IkSolve {
public:
    IkSolve() {
        benchmark::DoNotOptimize(&q_);
        benchmark::DoNotOptimize(&flags_);
    }

    int operator()(const IkTargets<Robot>& t, int i) { return Robot::ik(t.H[i], t.free[i], q_, flags_); }

private:
    std::array<ik::Q<Robot>, N> q_;
    std::array<typename Robot::Flags, N> flags_;
};

}  // namespace kingen::bench
