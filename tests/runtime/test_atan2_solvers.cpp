// Tests of atan2_solvers.hpp: the slides' ATAN2 examples, and every solver against equations built from
// random angles (each solution satisfies the equation, the angle used is among them), plus the
// borderline cases that decide none / one / two / any.
#include "kingen/rt/atan2_solvers.hpp"

#include "test_support.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

using namespace kingen::rt;
using kingen::rt::test::degrees;
using kingen::rt::test::pi;
using kingen::rt::test::Random;

namespace {

// Residuals are checked to 1e-12: the solvers' tolerance, far above the rounding of coefficients up to 10.
constexpr double residual_tolerance = 1e-12;

// The distance of the angle from the nearest solution, modulo 2 pi.
double miss(const AngleSolutions& solutions, double angle) {
    double nearest = INFINITY;
    for (double solution : solutions) nearest = std::min(nearest, std::abs(std::remainder(solution - angle, 2 * pi)));
    return nearest;
}

// Every solution within (-pi, pi] and within the tolerance of the equation; the count matches the status.
void check_solutions(const AngleSolutions& solutions, const std::function<double(double)>& residual) {
    const int expected_count = solutions.status == AngleStatus::two ? 2 : solutions.status == AngleStatus::none ? 0 : 1;
    CHECK(solutions.count == expected_count);
    CHECK(solutions.end() - solutions.begin() == expected_count);
    for (double theta : solutions) {
        CHECK(theta > -pi);
        CHECK(theta <= pi);
        CHECK(std::abs(residual(theta)) <= residual_tolerance);
    }
}

}  // namespace

TEST_CASE("slides' ATAN2 examples: ATAN2(-2, -2) = -135 deg, and ATAN2(2, 2) = +45 deg", "[atan2_solvers]") {
    CHECK(std::atan2(-2.0, -2.0) == Approx(-135 * degrees).epsilon(0).margin(1e-15));  // third quadrant
    // The slides print ATAN2(2, 2) = -45 deg "(Erster Quadrant)": wrong, the first quadrant's angle is +45 deg.
    CHECK(std::atan2(2.0, 2.0) == Approx(45 * degrees).epsilon(0).margin(1e-15));
    // ATAN2(a, b) for sin = a, cos = b: the normalized example through solve_sin_cos.
    const AngleSolutions third = solve_sin_cos(-std::sqrt(0.5), -std::sqrt(0.5));
    REQUIRE(third.status == AngleStatus::one);
    CHECK(third.angles[0] == Approx(-135 * degrees).epsilon(0).margin(1e-15));
    CHECK(solve_sin_cos(-2, -2).status == AngleStatus::none);  // sin^2 + cos^2 = 8: no angle
}

TEST_CASE("the slides' definition ATAN2(a, b) = +-arccos b (sign of a) is std::atan2 on the unit circle", "[atan2_solvers]") {
    Random random;
    for (int trial = 0; trial < 1000; ++trial) {
        const double theta = random.angle(), a = std::sin(theta), b = std::cos(theta);
        const double slides = a >= 0 ? std::acos(b) : -std::acos(b);
        // arccos loses accuracy near b = +-1 (its derivative is unbounded): to about sqrt(eps) there.
        CHECK(slides == Approx(std::atan2(a, b)).epsilon(0).margin(1e-7));
        CHECK(std::remainder(std::atan2(a, b) - theta, 2 * pi) == Approx(0).margin(1e-15));
    }
}

TEST_CASE("every solver at random angles: all solutions solve the equation, the angle is among them", "[atan2_solvers]") {
    Random random;
    double worst = 0;
    for (int trial = 0; trial < 10000; ++trial) {
        const double theta = random.angle(), c = std::cos(theta), s = std::sin(theta);
        const double a = random.uniform(-10, 10), b = random.uniform(-10, 10), k = random.uniform(-10, 10);
        CAPTURE(theta, a, b, k);

        const AngleSolutions sine = solve_sin(s);
        CHECK(sine.status == AngleStatus::two);
        check_solutions(sine, [&](double t) { return std::sin(t) - s; });
        worst = std::max(worst, miss(sine, theta));

        const AngleSolutions cosine = solve_cos(c);
        CHECK(cosine.status == AngleStatus::two);
        check_solutions(cosine, [&](double t) { return std::cos(t) - c; });
        worst = std::max(worst, miss(cosine, theta));

        const AngleSolutions both = solve_sin_cos(s, c);
        CHECK(both.status == AngleStatus::one);
        check_solutions(both, [&](double t) { return std::hypot(std::sin(t) - s, std::cos(t) - c); });
        worst = std::max(worst, miss(both, theta));

        // (k (-sin theta), k cos theta) is perpendicular to (cos theta, sin theta).
        const double za = -k * s, zb = k * c;
        const AngleSolutions zero = solve_cos_sin_zero(za, zb);
        CHECK(zero.status == AngleStatus::two);
        check_solutions(zero, [&](double t) { return za * std::cos(t) + zb * std::sin(t); });
        worst = std::max(worst, miss(zero, theta));
        CHECK(std::abs(std::remainder(zero.angles[0] - zero.angles[1], 2 * pi)) == Approx(pi).margin(1e-15));

        const double rhs = a * c + b * s;
        const AngleSolutions linear = solve_cos_sin(a, b, rhs);
        CHECK(linear.status == AngleStatus::two);
        check_solutions(linear, [&](double t) { return a * std::cos(t) + b * std::sin(t) - rhs; });
        worst = std::max(worst, miss(linear, theta));

        const double pc = a * c - b * s, pd = a * s + b * c;
        const AngleSolutions pair = solve_cos_sin_pair(a, b, pc, pd);
        CHECK(pair.status == AngleStatus::one);
        check_solutions(pair, [&](double t) {
            return std::hypot(a * std::cos(t) - b * std::sin(t) - pc, a * std::sin(t) + b * std::cos(t) - pd);
        });
        worst = std::max(worst, miss(pair, theta));
    }
    // The angle is well-conditioned except near double roots (rounding / distance to them): measured 5e-13.
    CHECK(worst <= 1e-11);
}

TEST_CASE("sin theta = a and cos theta = b: double roots at |a| = 1, none beyond", "[atan2_solvers]") {
    const auto angles = [](const AngleSolutions& s) { return std::vector<double>(s.begin(), s.end()); };
    CHECK(angles(solve_sin(0)) == std::vector<double>{0.0, pi});
    CHECK(angles(solve_sin(0.5)) == std::vector<double>{std::atan2(0.5, std::sqrt(0.75)), std::atan2(0.5, -std::sqrt(0.75))});
    for (double a : {1.0, 1 - 1e-13, 1 + 1e-13}) {
        CAPTURE(a);
        const AngleSolutions up = solve_sin(a), down = solve_sin(-a);
        CHECK(up.status == AngleStatus::one);
        CHECK(up.angles[0] == pi / 2);
        CHECK(down.status == AngleStatus::one);
        CHECK(down.angles[0] == -pi / 2);
        const AngleSolutions right = solve_cos(a), left = solve_cos(-a);
        CHECK(right.status == AngleStatus::one);
        CHECK(right.angles[0] == 0.0);
        CHECK(left.status == AngleStatus::one);
        CHECK(left.angles[0] == pi);
    }
    for (double a : {1 + 1e-9, 1.5, 1e300}) {
        CHECK(solve_sin(a).status == AngleStatus::none);
        CHECK(solve_sin(-a).status == AngleStatus::none);
        CHECK(solve_cos(a).status == AngleStatus::none);
        CHECK(solve_cos(-a).count == 0);
    }
    // Just inside the tolerance band the two roots are distinct but close.
    const AngleSolutions close = solve_sin(1 - 1e-9);
    CHECK(close.status == AngleStatus::two);
    check_solutions(close, [](double t) { return std::sin(t) - (1 - 1e-9); });
    CHECK(angles(solve_cos(0)) == std::vector<double>{pi / 2, -pi / 2});
}

TEST_CASE("a cos theta + b sin theta = 0: two solutions pi apart, any where a = b = 0", "[atan2_solvers]") {
    const AngleSolutions any = solve_cos_sin_zero(0, 0);
    CHECK(any.status == AngleStatus::any);
    CHECK(any.count == 1);
    CHECK(any.angles[0] == 0.0);  // the representative
    CHECK(solve_cos_sin_zero(1e-13, -1e-13).status == AngleStatus::any);
    const AngleSolutions vertical = solve_cos_sin_zero(1, 0);  // cos theta = 0
    CHECK(vertical.status == AngleStatus::two);
    CHECK(vertical.angles[0] == pi / 2);
    CHECK(vertical.angles[1] == -pi / 2);
    // Slides' (1) b sin - a cos = 0 is a cos + b sin = 0 with a negated: tan theta = a / b.
    const AngleSolutions slides = solve_cos_sin_zero(-3, 4);
    CHECK(std::tan(slides.angles[0]) == Approx(3.0 / 4.0));
    CHECK(std::tan(slides.angles[1]) == Approx(3.0 / 4.0));
}

TEST_CASE("a cos theta + b sin theta = c: none for c^2 > a^2 + b^2, one at equality, any for 0 = 0", "[atan2_solvers]") {
    const double a = 3, b = 4;  // r = 5
    const auto residual = [&](double c) { return [=](double t) { return a * std::cos(t) + b * std::sin(t) - c; }; };
    for (double c : {5.0, 5 + 1e-13, 5 - 1e-13}) {
        const AngleSolutions top = solve_cos_sin(a, b, c);
        CHECK(top.status == AngleStatus::one);
        CHECK(top.angles[0] == Approx(std::atan2(b, a)).margin(1e-15));
        check_solutions(top, residual(c));
        const AngleSolutions bottom = solve_cos_sin(a, b, -c);
        CHECK(bottom.status == AngleStatus::one);
        CHECK(bottom.angles[0] == Approx(std::atan2(b, a) - pi).margin(1e-15));
        check_solutions(bottom, residual(-c));
    }
    CHECK(solve_cos_sin(a, b, 5 + 1e-9).status == AngleStatus::none);
    CHECK(solve_cos_sin(a, b, -5.1).status == AngleStatus::none);
    // c = 0 is solve_cos_sin_zero's equation, with the same two angles (in another order).
    AngleSolutions homogeneous = solve_cos_sin(a, b, 0), zero = solve_cos_sin_zero(a, b);
    REQUIRE(homogeneous.status == AngleStatus::two);
    std::sort(homogeneous.angles.begin(), homogeneous.angles.end());
    std::sort(zero.angles.begin(), zero.angles.end());
    CHECK(homogeneous.angles[0] == Approx(zero.angles[0]).margin(1e-15));
    CHECK(homogeneous.angles[1] == Approx(zero.angles[1]).margin(1e-15));
    // Vanishing coefficients: every angle solves 0 = 0, none solves 0 = 1.
    CHECK(solve_cos_sin(0, 0, 0).status == AngleStatus::any);
    CHECK(solve_cos_sin(0, 0, 1).status == AngleStatus::none);
    // Results wrap into (-pi, pi]: atan2(b, a) + delta = (pi - 1e-3) + 2 pi / 3 would exceed pi here.
    const AngleSolutions wrapped = solve_cos_sin(-1, 1e-3, -0.5);
    CHECK(wrapped.status == AngleStatus::two);
    check_solutions(wrapped, [](double t) { return -std::cos(t) + 1e-3 * std::sin(t) + 0.5; });
}

TEST_CASE("the pair a cos - b sin = c, a sin + b cos = d: one solution if |(c, d)| = |(a, b)|", "[atan2_solvers]") {
    const AngleSolutions quarter = solve_cos_sin_pair(1, 0, 0, 1);  // (1, 0) rotated to (0, 1)
    CHECK(quarter.status == AngleStatus::one);
    CHECK(quarter.angles[0] == pi / 2);
    const AngleSolutions half = solve_cos_sin_pair(3, 4, -3, -4);
    CHECK(half.status == AngleStatus::one);
    CHECK(half.angles[0] == Approx(pi).margin(1e-15));
    CHECK(solve_cos_sin_pair(3, 4, 3, 4.1).status == AngleStatus::none);  // lengths 5 and 5.06
    CHECK(solve_cos_sin_pair(3, 4, 0, 5 + 1e-13).status == AngleStatus::one);
    CHECK(solve_cos_sin_pair(0, 0, 0, 0).status == AngleStatus::any);
    CHECK(solve_cos_sin_pair(0, 0, 1, 0).status == AngleStatus::none);
}

TEST_CASE("the slides' misprinted forms would not solve their equations", "[atan2_solvers]") {
    // "sin theta = a => theta = +-ATAN2(sqrt(1 - a^2), a)" gives acos a: for a = 0.5, +-60 deg, sin = 0.87.
    const double a = 0.5;
    CHECK(std::sin(std::atan2(std::sqrt(1 - a * a), a)) != Approx(a));
    // "... = c => theta = ATAN2(b, a) +- ATAN2(sqrt(a^2 + b^2 + c^2), c)": with a = 3, b = 4, c = 0 the
    // solutions are atan2(4, 3) +- 90 deg; the misprint gives +- atan2(5, 0) = 90 deg as well, but for
    // c = 4 it misses.
    const double b = 4, c = 4, misprint = std::atan2(b, 3.0) + std::atan2(std::sqrt(9 + b * b + c * c), c);
    CHECK(3 * std::cos(misprint) + b * std::sin(misprint) != Approx(c));
    for (double theta : solve_cos_sin(3, b, c)) CHECK(3 * std::cos(theta) + b * std::sin(theta) == Approx(c));
}
