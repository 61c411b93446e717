// The slides' atan2 toolbox ("Winkelberechnung mit ATAN2"): every solution of the trigonometric equations
// that solving a matrix equation R_1^-1 R = R_2 R_3 for its angles leads to.
#pragma once

#include <array>

namespace kingen::rt {

// How many angles solve an equation: none, one (a double root, or an equation with a unique solution),
// two, or any (the coefficients vanish, every angle solves it).
enum class AngleStatus { none, one, two, any };

// Up to two angles in (-pi, pi], in radians; iterate with range-for. For `any`, one representative is
// stored, the angle 0 (the convention the Euler angles use for their free angle).
struct AngleSolutions {
    AngleStatus status = AngleStatus::none;
    int count = 0;
    std::array<double, 2> angles{};

    const double* begin() const { return angles.data(); }
    const double* end() const { return angles.data() + count; }
};

// Absolute tolerance on the equations' residuals and coefficients, by default 1e-12 (as
// Eigen::NumTraits<double>::dummy_precision(), the generated kernels' threshold) for coefficients of
// order 1; scale it with them. It decides the status where rounding would otherwise: a right-hand side
// within the tolerance of its largest attainable value is a double root (one solution, not none or two
// that differ by rounding), coefficients within it of 0 are 0. Every returned angle satisfies its
// equation to within the tolerance (plus rounding; 2 x tolerance for `any`).
inline constexpr double angle_equation_tolerance = 1e-12;

// sin theta = a, cos theta = b together (the slides' definition of ATAN2): theta = atan2(a, b), one
// solution if a^2 + b^2 = 1, else none.
AngleSolutions solve_sin_cos(double a, double b, double tolerance = angle_equation_tolerance);

// sin theta = a: theta = atan2(a, +-sqrt(1 - a^2)); one where |a| = 1, none where |a| > 1.
// (The slides print ATAN2(sqrt(1 - a^2), a), which solves cos theta = a.)
AngleSolutions solve_sin(double a, double tolerance = angle_equation_tolerance);

// cos theta = b: theta = atan2(+-sqrt(1 - b^2), b); one where |b| = 1, none where |b| > 1.
// (The slides print +-ATAN2(b, +-sqrt(1 - b^2)), which solves sin theta = b.)
AngleSolutions solve_cos(double b, double tolerance = angle_equation_tolerance);

// a cos theta + b sin theta = 0: theta = atan2(a, -b) and atan2(-a, b), pi apart; any where a = b = 0.
AngleSolutions solve_cos_sin_zero(double a, double b, double tolerance = angle_equation_tolerance);

// a cos theta + b sin theta = c, i.e. r cos(theta - atan2(b, a)) = c with r^2 = a^2 + b^2:
// theta = atan2(b, a) +- atan2(sqrt(a^2 + b^2 - c^2), c) (the slides print "+ c^2"); one where
// c^2 = a^2 + b^2, none where c^2 > a^2 + b^2, any where a = b = c = 0.
AngleSolutions solve_cos_sin(double a, double b, double c, double tolerance = angle_equation_tolerance);

// a cos theta - b sin theta = c and a sin theta + b cos theta = d, i.e. (c, d) is (a, b) rotated by theta:
// theta = atan2(a d - b c, a c + b d), one solution where a^2 + b^2 != 0 and c^2 + d^2 = a^2 + b^2
// (otherwise no rotation takes (a, b) to (c, d): none); any where a = b = c = d = 0.
AngleSolutions solve_cos_sin_pair(double a, double b, double c, double d, double tolerance = angle_equation_tolerance);

}  // namespace kingen::rt
