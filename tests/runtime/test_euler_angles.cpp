// Tests of euler_angles.hpp: the twelve moving-axes sequences and RPY against the lecture (2.17)-(2.20),
// the slides' RPY example and the generator's formulas, with round trips at, near and away from the
// singular sets.
#include "kingen/rt/euler_angles.hpp"

#include "kingen/rt/homogeneous.hpp"
#include "kingen/rt/rotation.hpp"
#include "test_support.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>

using namespace kingen::rt;
using kingen::rt::test::degrees;
using kingen::rt::test::IsNear;
using kingen::rt::test::pi;
using kingen::rt::test::Random;

namespace {

Eigen::Matrix3d matrix(std::initializer_list<double> row_major) {
    return Eigen::Matrix3d(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(row_major.begin()));
}

// The difference of two angles, as an angle in [-pi, pi].
double angle_difference(double x, double y) { return std::remainder(x - y, 2 * pi); }

double max_error(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) { return (A - B).cwiseAbs().maxCoeff(); }

// R_i(a) R_j(b) R_k(c) by Eigen's AngleAxis: a product formed independently of euler_rotation, with
// its own rounding (entries that vanish at the singular set come out as cancellations, not as products).
Eigen::Matrix3d angle_axis_product(EulerSequence sequence, double a, double b, double c) {
    const std::array<int, 3> s = euler_axes(sequence);
    const auto axis = [](int n) { return Eigen::Vector3d(Eigen::Vector3d::Unit(n)); };
    return (Eigen::AngleAxisd(a, axis(s[0])) * Eigen::AngleAxisd(b, axis(s[1])) * Eigen::AngleAxisd(c, axis(s[2])))
        .toRotationMatrix();
}

// The generator's symbolic inverse (generator/kingen/derive/orientation.cpp, `inverse`) transcribed, to
// hold the runtime to the same convention: regular formulas and the singular choice c = 0.
struct GeneratorFormulas {
    Eigen::Vector3d regular, singular;
    double distance;
};

GeneratorFormulas generator_formulas(const Eigen::Matrix3d& R, EulerSequence sequence) {
    const std::array<int, 3> s = euler_axes(sequence);
    const int i = s[0], j = s[1], m = 3 - i - j;
    const double p = (j - i + 3) % 3 == 1 ? 1 : -1;
    GeneratorFormulas out;
    double a, b, c;
    if (s[2] == i) {
        out.distance = std::sqrt(R(i, j) * R(i, j) + R(i, m) * R(i, m));
        b = std::atan2(out.distance, R(i, i));
        a = std::atan2(R(j, i), -p * R(m, i));
        c = std::atan2(R(i, j), p * R(i, m));
    } else {
        out.distance = std::sqrt(R(i, i) * R(i, i) + R(i, j) * R(i, j));
        b = std::atan2(p * R(i, m), out.distance);
        a = std::atan2(-p * R(j, m), R(m, m));
        c = std::atan2(-p * R(i, j), R(i, i));
    }
    out.regular = {a, b, c};
    out.singular = {std::atan2(p * R(m, j), R(j, j)), b, 0};
    return out;
}

// The singular values of the middle angle: sin b = 0 (proper Euler) or cos b = 0 (Tait-Bryan).
std::array<double, 2> singular_middle_angles(EulerSequence sequence) {
    if (is_proper_euler(sequence)) return {0.0, pi};
    return {pi / 2, -pi / 2};
}

}  // namespace

TEST_CASE("the twelve sequences: names, axes and the product about moving axes", "[euler_angles]") {
    int proper = 0;
    for (EulerSequence sequence : euler_sequences) {
        const std::string_view name = euler_sequence_name(sequence);
        CAPTURE(std::string(name));
        REQUIRE(euler_sequence(name) == sequence);
        const std::array<int, 3> s = euler_axes(sequence);
        CHECK(name == std::string{char('x' + s[0]), char('x' + s[1]), char('x' + s[2])});
        CHECK(s[0] != s[1]);
        CHECK(s[1] != s[2]);
        CHECK(is_proper_euler(sequence) == (s[0] == s[2]));
        proper += is_proper_euler(sequence);
        Random random;
        for (int trial = 0; trial < 100; ++trial) {
            const double a = random.angle(), b = random.angle(), c = random.angle();
            CHECK_THAT(euler_rotation(sequence, a, b, c), IsNear(angle_axis_product(sequence, a, b, c)));
            CHECK(euler_rotation(sequence, Eigen::Vector3d(a, b, c)) == euler_rotation(sequence, a, b, c));
        }
    }
    CHECK(proper == 6);
    CHECK(euler_sequence("rpy") == std::nullopt);
    CHECK(euler_sequence("zz") == std::nullopt);
    CHECK(euler_sequence("zzy") == std::nullopt);
}

TEST_CASE("zyz is (2.17) and RPY is (2.19): Rz(phi) Ry(theta) Rx(psi) with roll = psi about x", "[euler_angles]") {
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const double phi = random.angle(), theta = random.angle(), psi = random.angle();
        const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta),
                     cp = std::cos(psi), sp = std::sin(psi);
        const Eigen::Matrix3d printed_2_17 = matrix({ct * cf * cp - sf * sp, -cp * sf - ct * cf * sp, cf * st,
                                                     ct * cp * sf + cf * sp, cf * cp - ct * sf * sp, st * sf,
                                                     -cp * st, st * sp, ct});
        const Eigen::Matrix3d printed_2_19 = matrix({ct * cf, cf * st * sp - cp * sf, cf * cp * st + sf * sp,
                                                     ct * sf, cf * cp + st * sf * sp, cp * st * sf - cf * sp,
                                                     -st, ct * sp, ct * cp});
        CHECK_THAT(euler_rotation(EulerSequence::zyz, phi, theta, psi), IsNear(printed_2_17));
        CHECK_THAT(rpy_rotation(psi, theta, phi), IsNear(printed_2_19));
        // RPY about fixed axes is zyx about moving axes, read backwards.
        CHECK(rpy_rotation(psi, theta, phi) == euler_rotation(EulerSequence::zyx, phi, theta, psi));
    }
}

TEST_CASE("R -> angles -> R at random rotations, for all twelve sequences", "[euler_angles]") {
    Random random;
    double worst_reproduction = 0, worst_recovery = 0, worst_generator = 0;
    for (EulerSequence sequence : euler_sequences) {
        CAPTURE(std::string(euler_sequence_name(sequence)));
        const bool proper = is_proper_euler(sequence);
        for (int trial = 0; trial < 1000; ++trial) {
            // Rotations about random axes: no relation to the sequence's own product.
            const Eigen::Matrix3d R = rotation_about(random.unit_vector(), random.angle());
            const EulerAngles e = euler_angles(R, sequence);
            REQUIRE(e.angles.allFinite());
            CHECK_FALSE(e.singular);
            worst_reproduction = std::max(worst_reproduction, max_error(euler_rotation(sequence, e.angles), R));
            // The branch: b in [0, pi] or [-pi/2, pi/2], a and c in [-pi, pi].
            CHECK(e.angles.cwiseAbs().maxCoeff() <= pi);
            if (proper) CHECK(e.angles[1] >= 0);
            if (!proper) CHECK(std::abs(e.angles[1]) <= pi / 2);
            // The generator's formulas agree where they are well-conditioned: away from the singular
            // set, errors of the entries are divided by the distance to it.
            const GeneratorFormulas g = generator_formulas(R, sequence);
            CHECK(e.distance == Approx(g.distance).epsilon(0).margin(1e-15));
            if (g.distance > 1e-3)
                for (int n = 0; n < 3; ++n)
                    worst_generator = std::max(worst_generator, std::abs(angle_difference(e.angles[n], g.regular[n])));

            // Angles in the branch are recovered from their product.
            const double a = random.angle(), c = random.angle();
            const double b = proper ? random.uniform(0, pi) : random.uniform(-pi / 2, pi / 2);
            const EulerAngles back = euler_angles(euler_rotation(sequence, a, b, c), sequence);
            if (back.distance > 1e-3)
                worst_recovery = std::max({worst_recovery, std::abs(angle_difference(back.angles[0], a)),
                                           std::abs(back.angles[1] - b), std::abs(angle_difference(back.angles[2], c))});
        }
    }
    CHECK(worst_reproduction <= 1e-14);
    // Angle errors near the edge of the distance filter are rounding / 1e-3.
    CHECK(worst_recovery <= 1e-12);
    CHECK(worst_generator <= 1e-12);
}

TEST_CASE("exactly at the singular set: flag set, c = 0, R reproduced, a is a + c or a - c", "[euler_angles]") {
    Random random;
    double worst = 0;
    for (EulerSequence sequence : euler_sequences) {
        CAPTURE(std::string(euler_sequence_name(sequence)));
        for (double b : singular_middle_angles(sequence)) {
            CAPTURE(b);
            for (int trial = 0; trial < 100; ++trial) {
                const double a = random.angle(), c = random.angle();
                for (const Eigen::Matrix3d& R : {euler_rotation(sequence, a, b, c), angle_axis_product(sequence, a, b, c)}) {
                    const EulerAngles e = euler_angles(R, sequence);
                    REQUIRE(e.angles.allFinite());
                    CHECK(e.singular);
                    CHECK(e.distance < 1e-15);
                    CHECK(e.angles[2] == 0.0);
                    CHECK(std::abs(angle_difference(e.angles[1], b)) < 1e-15);
                    worst = std::max(worst, max_error(euler_rotation(sequence, e.angles), R));
                    // Loesung 2.2: at b = 0 only a + c is determined, at b = pi only a - c.
                    if (is_proper_euler(sequence))
                        CHECK(std::abs(angle_difference(e.angles[0], b == 0 ? a + c : a - c)) < 1e-14);
                    // The generator's singular formulas: a and c exactly, b up to its distance's rounding.
                    const Eigen::Vector3d g = generator_formulas(R, sequence).singular;
                    CHECK(e.angles[0] == g[0]);
                    CHECK(e.angles[1] == Approx(g[1]).epsilon(0).margin(1e-15));
                    CHECK(e.angles[2] == g[2]);
                }
            }
        }
    }
    CHECK(worst <= 1e-14);
}

TEST_CASE("1e-9 from the singular set: the regular result and the singular convention both reproduce R", "[euler_angles]") {
    Random random;
    double worst_regular = 0, worst_singular = 0;
    for (EulerSequence sequence : euler_sequences) {
        CAPTURE(std::string(euler_sequence_name(sequence)));
        for (double singular_b : singular_middle_angles(sequence)) {
            for (double offset : {1e-9, -1e-9}) {
                const double b = singular_b + offset;
                for (int trial = 0; trial < 100; ++trial) {
                    const double a = random.angle(), c = random.angle();
                    // Q^T (Q R) rounds every entry absolutely (to ~1e-16, where the products round the
                    // small entries relatively): a alone is then off by ~1e-7, which the c taken from
                    // R_i(a)^T R makes up for. (Measured for zyz: the generator's separate atan2 for c leaves
                    // R off by 5e-7 there.)
                    const Eigen::Matrix3d Q = rotation_about(random.unit_vector(), random.angle());
                    const Eigen::Matrix3d QR = Q * euler_rotation(sequence, a, b, c);
                    for (const Eigen::Matrix3d& R : {euler_rotation(sequence, a, b, c), angle_axis_product(sequence, a, b, c),
                                                     Eigen::Matrix3d(Q.transpose() * QR)}) {
                        const EulerAngles regular = euler_angles(R, sequence);
                        REQUIRE(regular.angles.allFinite());
                        CHECK_FALSE(regular.singular);
                        CHECK(regular.distance == Approx(1e-9).epsilon(1e-5));
                        worst_regular = std::max(worst_regular, max_error(euler_rotation(sequence, regular.angles), R));
                        // A caller's tolerance above the distance selects the convention c = 0, off by
                        // about the distance.
                        const EulerAngles forced = euler_angles(R, sequence, 1e-8);
                        CHECK(forced.singular);
                        CHECK(forced.angles[2] == 0.0);
                        worst_singular = std::max(worst_singular, max_error(euler_rotation(sequence, forced.angles), R));
                    }
                }
            }
        }
    }
    // Measured: the regular result to rounding, the singular one to about the distance 1e-9.
    CHECK(worst_regular <= 1e-14);
    CHECK(worst_singular <= 1e-8);
}

TEST_CASE("Loesung 2.2 (2.18) and the slides' elimination give the zyz angles", "[euler_angles]") {
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Matrix3d R = rotation_about(random.unit_vector(), random.angle());
        const EulerAngles e = euler_angles(R, EulerSequence::zyz);
        const double phi = e.angles[0], theta = e.angles[1], psi = e.angles[2];
        // (2.18) with the quadrants chosen for sin theta > 0; lecture indices are 1-based.
        CHECK(phi == Approx(std::atan2(R(1, 2), R(0, 2))).margin(1e-13));
        CHECK(psi == Approx(std::atan2(R(2, 1), -R(2, 0))).margin(1e-13));
        CHECK(theta == Approx(std::atan2(std::hypot(R(0, 2), R(1, 2)), R(2, 2))).margin(1e-13));
        // "Bestimmung von Eulerwinkeln" from Rz(alpha)^T R = Ry(beta) Rz(gamma), (n o a) the columns of R:
        // alpha = ATAN2(a_y, a_x), beta = ATAN2(C a_x + S a_y, a_z) and, from (2.1) and (2.2),
        // gamma = ATAN2(-S n_x + C n_y, -S o_x + C o_y). (The slides print C n_x + S n_y as the sine, which
        // is (1.1)'s C beta C gamma.)
        const double alpha = std::atan2(R(1, 2), R(0, 2)), C = std::cos(alpha), S = std::sin(alpha);
        CHECK(phi == Approx(alpha).margin(1e-13));
        CHECK(theta == Approx(std::atan2(C * R(0, 2) + S * R(1, 2), R(2, 2))).margin(1e-13));
        CHECK(psi == Approx(std::atan2(-S * R(0, 0) + C * R(1, 0), -S * R(0, 1) + C * R(1, 1))).margin(1e-13));
    }
}

TEST_CASE("RPY: R -> (roll, pitch, yaw) -> R, and Loesung 2.3 (2.20)", "[euler_angles]") {
    Random random;
    double worst = 0;
    for (int trial = 0; trial < 1000; ++trial) {
        const Eigen::Matrix3d R = rotation_about(random.unit_vector(), random.angle());
        const RollPitchYaw rpy = rpy_angles(R);
        CHECK_FALSE(rpy.singular);
        worst = std::max(worst, max_error(rpy_rotation(rpy.roll, rpy.pitch, rpy.yaw), R));
        CHECK(std::abs(rpy.pitch) <= pi / 2);
        CHECK(rpy.vector() == Eigen::Vector3d(rpy.roll, rpy.pitch, rpy.yaw));
        // (2.20) with cos theta > 0: phi about z is yaw, psi about x is roll.
        CHECK(rpy.yaw == Approx(std::atan2(R(1, 0), R(0, 0))).margin(1e-13));
        CHECK(rpy.pitch == Approx(std::atan2(-R(2, 0), std::hypot(R(2, 1), R(2, 2)))).margin(1e-13));
        CHECK(rpy.roll == Approx(std::atan2(R(2, 1), R(2, 2))).margin(1e-13));
        // The generator's rpy is its zyx with the angles reversed.
        const EulerAngles zyx = euler_angles(R, EulerSequence::zyx);
        CHECK(rpy.vector() == zyx.angles.reverse());
    }
    CHECK(worst <= 1e-14);
}

TEST_CASE("RPY at pitch = +-90 deg: roll = 0 and the flag; nearby both results reproduce R", "[euler_angles]") {
    Random random;
    for (double pitch : {pi / 2, -pi / 2}) {
        for (int trial = 0; trial < 100; ++trial) {
            const double roll = random.angle(), yaw = random.angle();
            const Eigen::Matrix3d R = rpy_rotation(roll, pitch, yaw);
            const RollPitchYaw at = rpy_angles(R);
            CHECK(at.singular);
            CHECK(at.roll == 0.0);
            CHECK(at.pitch == Approx(pitch).margin(1e-15));
            CHECK_THAT(rpy_rotation(at.roll, at.pitch, at.yaw), IsNear(R, 1e-14));
            const Eigen::Matrix3d near = rpy_rotation(roll, pitch - std::copysign(1e-9, pitch), yaw);
            const RollPitchYaw regular = rpy_angles(near), forced = rpy_angles(near, 1e-8);
            CHECK_FALSE(regular.singular);
            CHECK_THAT(rpy_rotation(regular.roll, regular.pitch, regular.yaw), IsNear(near, 1e-14));
            CHECK(forced.singular);
            CHECK(forced.roll == 0.0);
            CHECK_THAT(rpy_rotation(forced.roll, forced.pitch, forced.yaw), IsNear(near, 1e-8));
        }
    }
}

TEST_CASE("slides' example: (-7, 0, 8, 0 deg, 90 deg, 90 deg) RPY is A, and A gives back (0, 90, 90) deg", "[euler_angles]") {
    // Beschreibungsvektor (x, y, z, alpha, beta, gamma), R = Rz(gamma) Ry(beta) Rx(alpha).
    const Eigen::Matrix3d R = rpy_rotation(0 * degrees, 90 * degrees, 90 * degrees);
    const Eigen::Matrix4d A = homogeneous(R, Eigen::Vector3d(-7, 0, 8));
    Eigen::Matrix4d printed;
    printed << 0, -1, 0, -7,  //
        0, 0, 1, 0,           //
        -1, 0, 0, 8,          //
        0, 0, 0, 1;
    CHECK_THAT(A, IsNear(printed));
    // pitch = 90 deg: alpha and gamma are only determined together ("gamma = 90 deg - alpha"); the slides
    // choose alpha = 0, as rpy_angles does, both from the exact printed matrix and from the computed one.
    for (const Eigen::Matrix3d& from : {Eigen::Matrix3d(printed.topLeftCorner<3, 3>()), R}) {
        const RollPitchYaw rpy = rpy_angles(from);
        CHECK(rpy.singular);
        CHECK(rpy.roll == 0.0);
        CHECK(rpy.pitch == Approx(90 * degrees).margin(1e-15));
        CHECK(rpy.yaw == Approx(90 * degrees).margin(1e-15));
    }
}
