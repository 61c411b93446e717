// detail::SinCos of a --simd header (the UR5's) against a long double reference and std::sin/std::cos, for the
// instruction set each simd test program is built for.
#include "ur5_simd.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace {

// |x − reference| in units in the last place of the reference's double.
double ulps(double x, long double reference) {
    const double r = static_cast<double>(reference);
    const double ulp = std::nextafter(std::fabs(r), INFINITY) - std::fabs(r);
    return static_cast<double>(std::fabs(static_cast<long double>(x) - reference)) / ulp;
}

}  // namespace

TEST_CASE("detail::SinCos: within 1 ulp of sin and cos, and within 4e-16 of std::sin and std::cos", "[simd]") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(-20.0, 20.0);
    double worst_ulps = 0, worst_difference = 0;
    for (int n = 0; n < 20000; ++n) {
        std::array<double, 7> a;
        for (double& x : a) x = angle(rng);
        const ur5_simd::detail::SinCos<double, 7> trig(a);
        for (int i = 0; i < 7; ++i) {
            worst_ulps = std::max({worst_ulps, ulps(trig.s[i], sinl(a[i])), ulps(trig.c[i], cosl(a[i]))});
            worst_difference = std::max({worst_difference, std::fabs(trig.s[i] - std::sin(a[i])),
                                         std::fabs(trig.c[i] - std::cos(a[i]))});
        }
    }
    WARN("SinCos, " << ur5_simd::detail::Batch::size << " lanes: " << worst_ulps << " ulp, " << worst_difference
                    << " from std");
    CHECK(worst_ulps <= 1.0);
    CHECK(worst_difference <= 4e-16);
}
