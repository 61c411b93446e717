// Tests of rotation.hpp against the lecture's printed matrices (2.6-2.8, 2.11, 2.12, 2.17, 2.19).
#include "kingen/rt/rotation.hpp"

#include "test_support.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <initializer_list>

using namespace kingen::rt;
using kingen::rt::test::degrees;
using kingen::rt::test::IsNear;
using kingen::rt::test::Random;

namespace {

Eigen::Matrix3d matrix(std::initializer_list<double> row_major) {
    return Eigen::Matrix3d(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(row_major.begin()));
}

}  // namespace

TEST_CASE("elementary rotations are (2.6)-(2.8) and lie in SO(3)", "[rotation]") {
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const double a = random.angle(), c = std::cos(a), s = std::sin(a);
        CHECK_THAT(rotation_x(a), IsNear(matrix({1, 0, 0, 0, c, -s, 0, s, c})));
        CHECK_THAT(rotation_y(a), IsNear(matrix({c, 0, s, 0, 1, 0, -s, 0, c})));
        CHECK_THAT(rotation_z(a), IsNear(matrix({c, -s, 0, s, c, 0, 0, 0, 1})));
        for (const Eigen::Matrix3d& R : {rotation_x(a), rotation_y(a), rotation_z(a)}) {
            CHECK_THAT(R * R.transpose(), IsNear(Eigen::Matrix3d::Identity()));
            CHECK(R.determinant() == Approx(1.0).epsilon(0).margin(1e-14));
        }
        // Formula collection: R_{-a} = R_a^T.
        CHECK_THAT(rotation_x(-a), IsNear(rotation_x(a).transpose()));
        CHECK_THAT(rotation_y(-a), IsNear(rotation_y(a).transpose()));
        CHECK_THAT(rotation_z(-a), IsNear(rotation_z(a).transpose()));
    }
}

TEST_CASE("Beispiel 2.2: Rx(alpha) Ry(beta) is (2.11), Ry(beta) Rx(alpha) is (2.12), and they differ", "[rotation]") {
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const double alpha = random.angle(), beta = random.angle();
        const double ca = std::cos(alpha), sa = std::sin(alpha), cb = std::cos(beta), sb = std::sin(beta);
        const Eigen::Matrix3d printed_2_11 = matrix({cb, 0, sb, sa * sb, ca, -sa * cb, -ca * sb, sa, ca * cb});
        const Eigen::Matrix3d printed_2_12 = matrix({cb, sa * sb, ca * sb, 0, ca, -sa, -sb, cb * sa, ca * cb});
        CHECK_THAT(rotation_x(alpha) * rotation_y(beta), IsNear(printed_2_11));
        CHECK_THAT(rotation_y(beta) * rotation_x(alpha), IsNear(printed_2_12));
        // Entry (1,0) of the difference is sa*sb; avoid the rare angles where both products agree.
        if (std::abs(sa * sb) > 1e-3) CHECK_THAT(printed_2_11, !IsNear(printed_2_12));
    }
}

TEST_CASE("Euler angles ZYZ: Rz(phi) Ry(theta) Rz(psi) is (2.17)", "[rotation]") {
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const double phi = random.angle(), theta = random.angle(), psi = random.angle();
        const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta),
                     cp = std::cos(psi), sp = std::sin(psi);
        const Eigen::Matrix3d printed = matrix({ct * cf * cp - sf * sp, -cp * sf - ct * cf * sp, cf * st,
                                                ct * cp * sf + cf * sp, cf * cp - ct * sf * sp, st * sf,
                                                -cp * st, st * sp, ct});
        CHECK_THAT(rotation_z(phi) * rotation_y(theta) * rotation_z(psi), IsNear(printed));
    }
}

TEST_CASE("Roll-pitch-yaw: Rz(phi) Ry(theta) Rx(psi) is (2.19)", "[rotation]") {
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const double phi = random.angle(), theta = random.angle(), psi = random.angle();
        const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta),
                     cp = std::cos(psi), sp = std::sin(psi);
        const Eigen::Matrix3d printed = matrix({ct * cf, cf * st * sp - cp * sf, cf * cp * st + sf * sp,
                                                ct * sf, cf * cp + st * sf * sp, cp * st * sf - cf * sp,
                                                -st, ct * sp, ct * cp});
        CHECK_THAT(rotation_z(phi) * rotation_y(theta) * rotation_x(psi), IsNear(printed));
    }
}

TEST_CASE("slides' RPY example: Rz(90 deg) Ry(90 deg) Rx(0 deg)", "[rotation]") {
    const Eigen::Matrix3d R = rotation_z(90 * degrees) * rotation_y(90 * degrees) * rotation_x(0 * degrees);
    CHECK_THAT(R, IsNear(matrix({0, -1, 0, 0, 0, 1, -1, 0, 0})));
}

TEST_CASE("rotation_about reproduces the elementary rotations exactly on coordinate axes", "[rotation]") {
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const double a = random.angle();
        CHECK(rotation_about(Eigen::Vector3d::UnitX(), a) == rotation_x(a));
        CHECK(rotation_about(Eigen::Vector3d::UnitY(), a) == rotation_y(a));
        CHECK(rotation_about(Eigen::Vector3d::UnitZ(), a) == rotation_z(a));
    }
}

TEST_CASE("rotation_about a general unit axis is a rotation that keeps its axis", "[rotation]") {
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Vector3d u = random.unit_vector();
        const double a = random.angle(), b = random.angle();
        const Eigen::Matrix3d R = rotation_about(u, a);
        // Eigen's AngleAxis is an independent implementation of the same map.
        CHECK_THAT(R, IsNear(Eigen::AngleAxisd(a, u).toRotationMatrix()));
        CHECK_THAT(R * R.transpose(), IsNear(Eigen::Matrix3d::Identity()));
        CHECK(R.determinant() == Approx(1.0).epsilon(0).margin(1e-14));
        CHECK_THAT(R * u, IsNear(u));
        CHECK_THAT(rotation_about(u, a) * rotation_about(u, b), IsNear(rotation_about(u, a + b)));
        CHECK_THAT(rotation_about(Eigen::Vector3d(-u), a), IsNear(rotation_about(u, -a)));
    }
}
