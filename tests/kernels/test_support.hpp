// Shared by the kernel tests: seeded random joint configurations and rates, and worst-case deviation tracking.
#pragma once

#include "kingen/model/model.hpp"
#include "kingen/model/to_runtime.hpp"

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <limits>
#include <ostream>
#include <random>
#include <string>
#include <vector>

namespace kingen::kernel_tests {

inline constexpr int configurations = 1000;

// Uniform in each joint's spec limits, else in [-pi, pi] (revolute) or [-1, 1] (prismatic); fixed seed so
// a failure reproduces.
class ConfigurationSampler {
public:
    explicit ConfigurationSampler(const model::Model& m) : rng_(20240611) {
        const GiNaC::exmap parameters = model::parameter_values(m);
        const auto number = [&](const GiNaC::ex& e) {
            return GiNaC::ex_to<GiNaC::numeric>(e.subs(parameters).evalf()).to_double();
        };
        for (const model::Joint& j : m.joints) {
            const double bound = j.type == model::Joint::Type::revolute ? EIGEN_PI : 1.0;
            ranges_.emplace_back(j.limits ? number(j.limits->first) : -bound,
                                 j.limits ? number(j.limits->second) : bound);
        }
    }

    Eigen::VectorXd operator()() {
        Eigen::VectorXd q(static_cast<Eigen::Index>(ranges_.size()));
        for (std::size_t i = 0; i < ranges_.size(); ++i) q[static_cast<Eigen::Index>(i)] = ranges_[i](rng_);
        return q;
    }

private:
    std::mt19937 rng_;
    std::vector<std::uniform_real_distribution<double>> ranges_;
};

// Joint rates uniform in [-1, 1] (rad/s or m/s), seeded apart from the configurations so that drawing rates
// leaves every check's configurations the same.
class RateSampler {
public:
    explicit RateSampler(int dof) : rng_(20240612), dof_(dof) {}

    Eigen::VectorXd operator()() {
        Eigen::VectorXd qdot(dof_);
        for (Eigen::Index i = 0; i < dof_; ++i) qdot[i] = range_(rng_);
        return qdot;
    }

private:
    std::mt19937 rng_;
    std::uniform_real_distribution<double> range_{-1.0, 1.0};
    Eigen::Index dof_;
};

// max |a - b| over all entries; infinity if either has a NaN or infinity, so those cannot pass.
template <class A, class B>
double deviation(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
    const auto difference = (a.template cast<double>() - b.template cast<double>()).eval();
    return difference.allFinite() ? difference.cwiseAbs().maxCoeff() : std::numeric_limits<double>::infinity();
}

// The largest deviation seen, with the kernel and configuration where it occurred.
struct Worst {
    double deviation = 0.0;
    std::string kernel;
    Eigen::VectorXd q;

    void update(double d, const std::string& k, const Eigen::VectorXd& at) {
        if (kernel.empty() || d > deviation) *this = {d, k, at};
    }
};

inline std::ostream& operator<<(std::ostream& out, const Worst& w) {
    if (w.kernel.empty()) return out << "nothing to compare";
    return out << "max deviation " << w.deviation << " in " << w.kernel << " at q = [" << w.q.transpose() << "]";
}

// Always prints the worst case (WARN does not fail), then fails if it exceeds the tolerance; checked in units
// of the tolerance because Catch prints tiny doubles as 0.0.
inline void report(const std::string& what, const Worst& worst, double tolerance) {
    WARN(what << ": " << worst << " (tolerance " << tolerance << ")");
    CHECK(worst.deviation / tolerance <= 1.0);
}

}  // namespace kingen::kernel_tests
