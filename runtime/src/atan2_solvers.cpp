// The atan2 solutions of the slides' trigonometric equations, with the status decided by the tolerance.
#include "kingen/rt/atan2_solvers.hpp"

#include <cmath>

namespace kingen::rt {

namespace {

constexpr double pi = 3.141592653589793238462643383279502884;

// Into (-pi, pi]; sums of two atan2 values lie in [-2 pi, 2 pi], so one step suffices.
double wrap(double angle) {
    if (angle > pi) return angle - 2 * pi;
    if (angle <= -pi) return angle + 2 * pi;
    return angle;
}

AngleSolutions none() { return {}; }
AngleSolutions any() { return {AngleStatus::any, 1, {0.0, 0.0}}; }
AngleSolutions one(double angle) { return {AngleStatus::one, 1, {wrap(angle), 0.0}}; }
AngleSolutions two(double first, double second) { return {AngleStatus::two, 2, {wrap(first), wrap(second)}}; }

// sqrt(r^2 - x^2) for |x| <= r, as sqrt((r - |x|)(r + |x|)): no cancellation in r^2 - x^2 near |x| = r.
double leg(double r, double x) {
    const double ax = std::abs(x);
    return std::sqrt((r - ax) * (r + ax));
}

}  // namespace

AngleSolutions solve_sin_cos(double a, double b, double tolerance) {
    // The best angle atan2(a, b) misses (a, b) by |hypot(a, b) - 1|.
    if (std::abs(std::hypot(a, b) - 1) > tolerance) return none();
    return one(std::atan2(a, b));
}

AngleSolutions solve_sin(double a, double tolerance) {
    // The nearest |sin theta| to |a| is min(|a|, 1): beyond 1 + tolerance nothing reaches it; within the
    // tolerance of 1 the two roots pi/2 -+ acos|a| merge into the double root +-pi/2.
    const double gap = std::abs(a) - 1;
    if (gap > tolerance) return none();
    if (gap >= -tolerance) return one(std::atan2(a, 0.0));
    const double c = leg(1, a);
    return two(std::atan2(a, c), std::atan2(a, -c));
}

AngleSolutions solve_cos(double b, double tolerance) {
    const double gap = std::abs(b) - 1;
    if (gap > tolerance) return none();
    if (gap >= -tolerance) return one(std::atan2(0.0, b));  // 0 or pi
    const double s = leg(1, b);
    return two(std::atan2(s, b), std::atan2(-s, b));
}

AngleSolutions solve_cos_sin_zero(double a, double b, double tolerance) {
    // (cos theta, sin theta) is perpendicular to (a, b): +-(-b, a) / r.
    if (std::hypot(a, b) <= tolerance) return any();
    return two(std::atan2(a, -b), std::atan2(-a, b));
}

AngleSolutions solve_cos_sin(double a, double b, double c, double tolerance) {
    // a cos theta + b sin theta = r cos(theta - phi) with phi = atan2(b, a), r = hypot(a, b), so
    // cos(theta - phi) = c / r: theta - phi = +-delta, delta = atan2(sqrt(r^2 - c^2), c) in [0, pi].
    const double r = std::hypot(a, b);
    if (r <= tolerance) return std::abs(c) <= tolerance ? any() : none();
    const double gap = std::abs(c) - r;  // the best angle's residual, where positive
    if (gap > tolerance) return none();
    const double phi = std::atan2(b, a);
    if (gap >= -tolerance) return one(phi + (c >= 0 ? 0.0 : pi));
    const double delta = std::atan2(leg(r, c), c);
    return two(phi + delta, phi - delta);
}

AngleSolutions solve_cos_sin_pair(double a, double b, double c, double d, double tolerance) {
    // As complex numbers c + i d = (a + i b) e^{i theta}, so e^{i theta} = (c + i d)(a - i b) / r^2
    // = (a c + b d + i (a d - b c)) / r^2: a rotation exists iff |c + i d| = |a + i b|.
    const double r = std::hypot(a, b), s = std::hypot(c, d);
    if (r <= tolerance) return s <= tolerance ? any() : none();
    if (std::abs(r - s) > tolerance) return none();
    return one(std::atan2(a * d - b * c, a * c + b * d));
}

}  // namespace kingen::rt
