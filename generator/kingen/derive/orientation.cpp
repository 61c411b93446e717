// The orientation parametrisations' products and their inverses by atan2, with the singular sets.
#include "kingen/derive/orientation.hpp"

#include "kingen/symbolic/select.hpp"

#include <stdexcept>

namespace kingen::derive {
namespace {

using GiNaC::atan2;
using GiNaC::ex;
using GiNaC::sqrt;
using symbolic::select;

const char axis_letter[] = {'x', 'y', 'z'};

using Kind = Parametrisation::Kind;

// Where a of R_i(a) R_j(b) R_k(c) sits among the components; b sits at 1, c at 2 − this. RPY lists the
// angles in reverse: (roll, pitch, yaw) = (c, b, a).
int first_angle(const Parametrisation& as) { return as.kind == Kind::rpy ? 2 : 0; }

// +1 where (i, j, 3 − i − j) is a cyclic permutation of (x, y, z), i.e. e_i × e_j = +e_m.
int parity(int i, int j) { return (j - i + 3) % 3 == 1 ? 1 : -1; }

GiNaC::matrix elementary(int axis, const ex& angle) {
    GiNaC::matrix R = GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(3));
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    R(u, u) = cos(angle);
    R(u, v) = -sin(angle);
    R(v, u) = sin(angle);
    R(v, v) = cos(angle);
    return R;
}

// Shepperd's method: the largest of w, x, y, z (say k) is taken from the diagonal, the rest from off-diagonal
// sums, so that no division is by a small number; w ≥ 0. products[k][n] is 4 q_k q_n, a polynomial in R's
// entries, and the largest square 4 q_k² ≥ 1 (the four sum to 4). Row k is chosen first and only its entries go
// on: q = row / (2 sqrt(4 q_k²)), one square root and one division, never of another case's radicand, which can
// be 0 or, by rounding, negative (straight-line code evaluates every operand of a select, and would raise
// FE_INVALID or FE_DIVBYZERO there).
std::vector<ex> quaternion(const GiNaC::matrix& R) {
    const ex t = R(0, 0) + R(1, 1) + R(2, 2);
    const ex wx = R(2, 1) - R(1, 2), wy = R(0, 2) - R(2, 0), wz = R(1, 0) - R(0, 1);
    const ex xy = R(0, 1) + R(1, 0), xz = R(0, 2) + R(2, 0), yz = R(1, 2) + R(2, 1);
    const ex products[4][4] = {
        {1 + t, wx, wy, wz},
        {wx, 1 + R(0, 0) - R(1, 1) - R(2, 2), xy, xz},
        {wy, xy, 1 - R(0, 0) + R(1, 1) - R(2, 2), yz},
        {wz, xz, yz, 1 - R(0, 0) - R(1, 1) + R(2, 2)},
    };
    // 4w² − 4x² = 2 (t − R00) etc.: the squares are compared without computing them.
    const ex largest_yz = select(R(1, 1) > R(2, 2), R(1, 1), R(2, 2));
    const ex largest = select(R(0, 0) > largest_yz, R(0, 0), largest_yz);
    const auto choose = [&](const ex& w, const ex& x, const ex& y, const ex& z) {
        return select(t >= largest, w, select(R(0, 0) >= largest_yz, x, select(R(1, 1) >= R(2, 2), y, z)));
    };
    const auto row = [&](int n) { return choose(products[0][n], products[1][n], products[2][n], products[3][n]); };
    const ex square = choose(products[0][0], products[1][1], products[2][2], products[3][3]);
    // Only the w case has w ≥ 0 by construction; the others' sign follows row(0) = 4 w q_k. The sign goes into
    // the one factor that every component shares.
    const ex w_row = row(0);
    const ex half_reciprocal = 1 / (2 * sqrt(square));
    const ex scale = select(w_row < 0, -half_reciprocal, half_reciprocal);
    std::vector<ex> q{w_row * scale};
    for (int n = 1; n < 4; ++n) q.push_back(row(n) * scale);
    return q;
}

}  // namespace

std::vector<std::string> components(const Parametrisation& as) {
    switch (as.kind) {
        case Kind::rpy: return {"roll", "pitch", "yaw"};
        case Kind::quaternion: return {"w", "x", "y", "z"};
        case Kind::axis_angle: return {"x", "y", "z", "angle"};
        case Kind::euler: break;
    }
    return {"phi", "theta", "psi"};
}

GiNaC::matrix orientation_product(const Parametrisation& as, const std::vector<ex>& angles) {
    if (!as.angles()) throw std::invalid_argument("no elementary product for " + model::to_string(as));
    const int f = first_angle(as);
    const ex a = angles[f], b = angles[1], c = angles[2 - f];
    return elementary(as.axes[0], a).mul(elementary(as.axes[1], b)).mul(elementary(as.axes[2], c));
}

std::string product_text(const Parametrisation& as) {
    const std::vector<std::string> n = components(as);
    const int f = first_angle(as);
    const auto factor = [&](int axis, const std::string& angle) { return std::string("R") + axis_letter[axis] + "(" + angle + ")"; };
    return factor(as.axes[0], n[f]) + " " + factor(as.axes[1], n[1]) + " " + factor(as.axes[2], n[2 - f]);
}

namespace {

Inverse quaternion_inverse(const GiNaC::matrix& R) {
    Inverse out;
    out.regular = out.robust = quaternion(R);
    out.distance = 1;
    return out;
}

Inverse axis_angle_inverse(const GiNaC::matrix& R) {
    Inverse out;
    const std::vector<ex> q = quaternion(R);
    const ex n = sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    out.regular = {q[1] / n, q[2] / n, q[3] / n, 2 * atan2(n, q[0])};
    // n is 0 at angle 0, where the kernel selects the singular convention; straight-line code still evaluates the
    // regular axis, so it divides by 1 there rather than raise FE_INVALID. |q_i| ≤ n: no overflow for tiny n.
    const ex divisor = select(n > 0, n, ex(1));
    out.robust = {q[1] / divisor, q[2] / divisor, q[3] / divisor, out.regular[3]};
    out.singular = {1, 0, 0, 0};
    out.distance = n;
    out.singular_set = "angle = 0: the axis is not determined (x axis chosen)";
    return out;
}

// R_j(b) R_k(c) = R_{R_j(b) e_k}(c) R_j(b); on the singular set R_j(b) e_k = ±e_i, so R = R_i(a ± c) R_j(b)
// and only a ± c is determined: the sign at the first and at the second value of b.
std::string singular_set(const Parametrisation& as, int p) {
    const std::vector<std::string> n = components(as);
    const int f = first_angle(as);
    const std::string first = n[f], middle = n[1], last = n[2 - f];
    const auto determined = [&](const std::string& function, int sign0, const std::string& b0, int sign1,
                                const std::string& b1) {
        const auto combination = [&](int sign) { return first + (sign > 0 ? " + " : " - ") + last; };
        return function + "(" + middle + ") = 0: only " + combination(sign0) + " (" + middle + " = " + b0 + ") or " +
               combination(sign1) + " (" + middle + " = " + b1 + ") is determined; " + last + " = 0 is chosen";
    };
    if (as.proper()) return determined("sin", 1, "0", -1, "pi");  // R_j(0) e_i = e_i, R_j(pi) e_i = -e_i
    return determined("cos", p, "pi/2", -p, "-pi/2");            // R_j(±pi/2) e_k = ±e_j × e_k = ±p e_i
}

Inverse euler_inverse(const Parametrisation& as, const GiNaC::matrix& R) {
    Inverse out;
    const int i = as.axes[0], j = as.axes[1], m = 3 - i - j;
    const int p = parity(i, j);
    ex a, b, c;
    if (as.proper()) {  // proper Euler angles: the middle angle's sine vanishes on the singular set
        out.distance = sqrt(R(i, j) * R(i, j) + R(i, m) * R(i, m));
        b = atan2(out.distance, R(i, i));
        a = atan2(R(j, i), -p * R(m, i));
        c = atan2(R(i, j), p * R(i, m));
    } else {  // Tait-Bryan angles: the middle angle's cosine vanishes
        out.distance = sqrt(R(i, i) * R(i, i) + R(i, j) * R(i, j));
        b = atan2(p * R(i, m), out.distance);
        a = atan2(-p * R(j, m), R(m, m));
        c = atan2(-p * R(i, j), R(i, i));
    }
    out.singular_set = singular_set(as, p);
    // With the last angle 0, R = R_i(a) R_j(b), whose j-th column is R_i(a) e_j = cos(a) e_j + p sin(a) e_m.
    const ex a_singular = atan2(p * R(m, j), R(j, j));
    // Row j of X = R_i(a)^T R is a row of R_k(c) alone; with a = atan2(y, x) it is (x R[j] + p y R[m]) / r, and
    // atan2 ignores the common factor 1/r. Near the singular set a is inaccurate, and this c makes up for it.
    const ex y = as.proper() ? R(j, i) : -p * R(j, m), x = as.proper() ? -p * R(m, i) : R(m, m);
    const auto X = [&](int col) { return x * R(j, col) + p * y * R(m, col); };
    const ex c_robust = as.proper() ? atan2(-p * X(m), X(j)) : atan2(p * X(i), X(j));
    if (as.kind == Kind::rpy) {
        out.regular = {c, b, a};
        out.robust = {c_robust, b, a};
        out.singular = {0, b, a_singular};
    } else {
        out.regular = {a, b, c};
        out.robust = {a, b, c_robust};
        out.singular = {a_singular, b, 0};
    }
    return out;
}

}  // namespace

Inverse inverse(const Parametrisation& as, const GiNaC::matrix& R) {
    if (as.kind == Kind::quaternion) return quaternion_inverse(R);
    if (as.kind == Kind::axis_angle) return axis_angle_inverse(R);
    return euler_inverse(as, R);
}

}  // namespace kingen::derive
