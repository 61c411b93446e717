// Helpers shared by the runtime tests: an Eigen matrix matcher and seeded random inputs.
#pragma once

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <random>
#include <sstream>
#include <string>
#include <utility>

namespace kingen::rt::test {

// A few ulps of O(1..10) entries: what separately rounded but equivalent formulas may differ by.
constexpr double tolerance = 1e-14;
constexpr double pi = 3.141592653589793238462643383279502884;
constexpr double degrees = pi / 180.0;

// Max-norm comparison of Eigen matrices; on failure Catch prints both (through Eigen's operator<<).
class IsNear : public Catch::MatcherBase<Eigen::MatrixXd> {
public:
    explicit IsNear(Eigen::MatrixXd expected, double tol = tolerance) : expected_(std::move(expected)), tol_(tol) {}

    bool match(const Eigen::MatrixXd& actual) const override {
        return actual.rows() == expected_.rows() && actual.cols() == expected_.cols() &&
               (actual - expected_).cwiseAbs().maxCoeff() <= tol_;
    }
    std::string describe() const override {
        std::ostringstream out;
        out << "\nis within " << tol_ << " of\n" << expected_;
        return out.str();
    }

private:
    Eigen::MatrixXd expected_;
    double tol_;
};

// Fixed seeds keep every failure reproducible.
struct Random {
    std::mt19937 engine{20240517u};

    double uniform(double low, double high) { return std::uniform_real_distribution<double>(low, high)(engine); }
    double angle() { return uniform(-pi, pi); }
    Eigen::Vector3d vector() { return {uniform(-10, 10), uniform(-10, 10), uniform(-10, 10)}; }
    Eigen::Vector3d unit_vector() { return vector().normalized(); }
};

}  // namespace kingen::rt::test
