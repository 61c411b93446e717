// Generic check of one spec's C kernels against its C++ kernels, instantiated per spec by c_test.cpp.in: every
// kernel of every kind table, at 1000 seeded configurations, output by output and bit for bit.
#pragma once

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace kingen::c_tests {

// The C side: the kernel called `name` into a (and b), or false when the C header has none.
using Evaluate = bool (*)(const char* name, const double* q, const double* qd, double* a, double* b, bool* singular);

constexpr int configurations = 1000;

// What one call of a C++ kernel gave: its outputs in Eigen's (column-major) order, and the singular flag.
struct Result {
    std::vector<double> a, b;
    bool singular = false;
};

template <class M>
std::vector<double> flat(const M& m) {
    return {m.data(), m.data() + m.size()};
}

// Bit-identical, NaN included: the same operations in the same order give the same bits.
inline bool same_bits(const std::vector<double>& x, const std::vector<double>& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0;
}

// pose_and_jacobian_<F> and position_and_jacobian_<P>: two outputs by reference.
template <class Params, class First, class Second, class Q>
void call_pair(void (*f)(const Q&, First&, Second&, const Params&) noexcept, const Q& q, Result& r) {
    First first;
    Second second;
    f(q, first, second, Params{});
    r.a = flat(first);
    r.b = flat(second);
}

// Calls the C++ kernel of any kind's signature with the spec's parameters.
template <class Params, class Function, class Q>
Result call(Function* f, const Q& q, const Q& qd) {
    Result r;
    if constexpr (std::is_invocable_v<Function, const Q&, const Params&>) {
        r.a = flat(f(q, Params{}));
    } else if constexpr (std::is_invocable_v<Function, const Q&, const Q&, const Params&>) {
        r.a = flat(f(q, qd, Params{}));
    } else if constexpr (std::is_invocable_v<Function, const Q&, const Params&, bool*>) {
        r.a = flat(f(q, Params{}, &r.singular));
    } else {
        call_pair<Params>(f, q, r);
    }
    return r;
}

template <class Params, int dof>
class Checker {
public:
    explicit Checker(Evaluate c) : c_(c) {}

    // Every entry of one kind's table: the C kernel exists and gives the C++ kernel's bits at every configuration.
    template <class Table>
    void check(const Table& table) {
        using Q = Eigen::Matrix<double, dof, 1>;
        for (const auto& entry : table) {
            const std::string name(entry.name);
            INFO("kernel " << name);
            std::mt19937_64 rng(20261216);
            std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
            int identical = 0;
            for (int n = 0; n < configurations; ++n) {
                Q q, qd;
                for (int j = 0; j < dof; ++j) q[j] = angle(rng), qd[j] = angle(rng);
                const Result cpp = call<Params>(entry.function, q, qd);
                Result c{std::vector<double>(cpp.a.size()), std::vector<double>(cpp.b.size()), false};
                REQUIRE(c_(name.c_str(), q.data(), qd.data(), c.a.data(), c.b.empty() ? nullptr : c.b.data(), &c.singular));
                identical += same_bits(cpp.a, c.a) && same_bits(cpp.b, c.b) && cpp.singular == c.singular;
            }
            CHECK(identical == configurations);
            ++kernels_;
        }
    }

    int kernels() const { return kernels_; }

private:
    Evaluate c_;
    int kernels_ = 0;
};

}  // namespace kingen::c_tests
