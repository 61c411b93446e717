// Generic check of one spec's C kernels against its C++ kernels, instantiated per spec by c_test.cpp.in: every
// kernel of every kind table, at 1000 seeded configurations (every tenth axis-aligned) and q = 0, output by output and bit for bit, and
// neither raising a floating-point exception that a controller running with traps enabled would die of.
#pragma once

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <cfenv>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace kingen::c_tests {

// The C side: the kernel called `name` into a (and b), or false when the C header has none.
using Evaluate = bool (*)(const char* name, const double* q, const double* qd, double* a, double* b, bool* singular);

constexpr int configurations = 1000;

// The exceptions that traps (feenableexcept) turn into SIGFPE in safety-rated code; underflow and inexact are
// ordinary results.
constexpr int trapped = FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW;

// The trapped exceptions f() raises: the flags it sets, which is what a trap would fire on, without the signal.
template <class F>
int raised_by(F&& f) {
    std::feclearexcept(FE_ALL_EXCEPT);
    f();
    return std::fetestexcept(trapped);
}

inline std::string exception_names(int flags) {
    std::string out;
    const std::pair<int, const char*> names[] = {{FE_INVALID, "FE_INVALID"}, {FE_DIVBYZERO, "FE_DIVBYZERO"},
                                                 {FE_OVERFLOW, "FE_OVERFLOW"}};
    for (const auto& [flag, name] : names)
        if (flags & flag) out += (out.empty() ? "" : " ") + std::string(name);
    return out;
}

// What one call of a C++ kernel gave: its outputs in Eigen's (column-major) order, and the singular flag.
struct Result {
    std::vector<double> a, b;
    bool singular = false;
};

template <class M>
std::vector<double> flat(const M& m) {
    return {m.data(), m.data() + m.size()};
}

template <class M>
std::string text(const M& m) {
    std::ostringstream out;
    out << m;
    return out.str();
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

    // Every entry of one kind's table: the C kernel exists and gives the C++ kernel's bits at every configuration,
    // and neither raises a trapped exception (the first configuration where one does is reported), except at the
    // axis-aligned poses where `undefined_when_aligned`: there a loop's relative rotation can be by exactly pi,
    // where its orientation rows are undefined (README, Closed loops).
    template <class Table>
    void check(const Table& table, bool undefined_when_aligned = false) {
        using Q = Eigen::Matrix<double, dof, 1>;
        for (const auto& entry : table) {
            const std::string name(entry.name);
            INFO("kernel " << name);
            std::mt19937_64 rng(20261216);
            std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
            // Called through a volatile pointer: not inlined, so its arithmetic stays between clearing and testing.
            auto* volatile cpp_kernel = entry.function;
            int identical = 0;
            std::string raised;
            for (int n = 0; n <= configurations; ++n) {
                Q q, qd;
                for (int j = 0; j < dof; ++j) q[j] = angle(rng), qd[j] = angle(rng);
                // Every tenth an axis-aligned pose (home poses: multiples of pi/2), where entries of R are exact
                // zeros and ±1, the last one q = 0.
                const bool aligned = n % 10 == 0;
                if (aligned) q = (q * (2 / 3.14159)).array().round() * (3.14159265358979323846 / 2);
                if (n == configurations) q.setZero();
                Result cpp, c;
                const int cpp_raised = raised_by([&] { cpp = call<Params>(cpp_kernel, q, qd); });
                c = {std::vector<double>(cpp.a.size()), std::vector<double>(cpp.b.size()), false};
                bool found = false;
                const int c_raised = raised_by([&] {
                    found = c_(name.c_str(), q.data(), qd.data(), c.a.data(), c.b.empty() ? nullptr : c.b.data(), &c.singular);
                });
                REQUIRE(found);
                identical += same_bits(cpp.a, c.a) && same_bits(cpp.b, c.b) && cpp.singular == c.singular;
                if (raised.empty() && (cpp_raised || c_raised) && !(aligned && undefined_when_aligned))
                    raised = "C++: " + exception_names(cpp_raised) + ", C: " + exception_names(c_raised) + " at q = [" +
                             text(q.transpose()) + "]";
            }
            CHECK(identical == configurations + 1);
            CHECK(raised == "");
            ++kernels_;
        }
    }

    int kernels() const { return kernels_; }

private:
    Evaluate c_;
    int kernels_ = 0;
};

}  // namespace kingen::c_tests
