// Tests of homogeneous.hpp: (2.25)-(2.31), the slides' worked poses, and S(u) (2.37)-(2.43).
#include "kingen/rt/homogeneous.hpp"
#include "kingen/rt/rotation.hpp"

#include "test_support.hpp"

#include <Eigen/Geometry>

#include <initializer_list>
#include <utility>

using namespace kingen::rt;
using kingen::rt::test::degrees;
using kingen::rt::test::IsNear;
using kingen::rt::test::Random;

namespace {

Eigen::Matrix4d matrix(std::initializer_list<double> row_major) {
    return Eigen::Matrix4d(Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(row_major.begin()));
}

Eigen::Matrix3d random_rotation(Random& random) { return rotation_about(random.unit_vector(), random.angle()); }

Eigen::Matrix4d random_pose(Random& random) { return homogeneous(random_rotation(random), random.vector()); }

}  // namespace

TEST_CASE("homogeneous(R, d) is [R d; 0 1] and maps p_1 to d + R p_1 (2.22, 2.28)", "[homogeneous]") {
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Matrix3d R = random_rotation(random);
        const Eigen::Vector3d d = random.vector(), p = random.vector();
        const Eigen::Matrix4d H = homogeneous(R, d);
        CHECK(H.topLeftCorner<3, 3>() == R);
        CHECK(H.topRightCorner<3, 1>() == d);
        CHECK(H.bottomRows<1>() == Eigen::RowVector4d(0, 0, 0, 1));
        CHECK_THAT(H * p.homogeneous(), IsNear((d + R * p).homogeneous()));
        CHECK(homogeneous_translation(d) == homogeneous(Eigen::Matrix3d::Identity(), d));
    }
}

TEST_CASE("slides' RPY example: (-7, 0, 8, 0 deg, 90 deg, 90 deg) as a homogeneous matrix A", "[homogeneous]") {
    const Eigen::Matrix3d R = rotation_z(90 * degrees) * rotation_y(90 * degrees) * rotation_x(0 * degrees);
    const Eigen::Matrix4d A = homogeneous(R, Eigen::Vector3d(-7, 0, 8));
    CHECK_THAT(A, IsNear(matrix({0, -1, 0, -7,  //
                                 0, 0, 1, 0,    //
                                 -1, 0, 0, 8,   //
                                 0, 0, 0, 1})));
}

TEST_CASE("slides' chained poses: B_1H = T(3,3,0) Rz(90 deg), 1_2H = T(-5,-5,0) Rz(-180 deg)", "[homogeneous]") {
    const Eigen::Matrix4d rz90 = homogeneous(rotation_z(90 * degrees), Eigen::Vector3d::Zero());
    const Eigen::Matrix4d rz_180 = homogeneous(rotation_z(-180 * degrees), Eigen::Vector3d::Zero());
    const Eigen::Matrix4d B_1H = homogeneous_translation(Eigen::Vector3d(3, 3, 0)) * rz90;
    const Eigen::Matrix4d one_2H = homogeneous_translation(Eigen::Vector3d(-5, -5, 0)) * rz_180;
    CHECK_THAT(B_1H, IsNear(matrix({0, -1, 0, 3, 1, 0, 0, 3, 0, 0, 1, 0, 0, 0, 0, 1})));
    CHECK_THAT(one_2H, IsNear(matrix({-1, 0, 0, -5, 0, -1, 0, -5, 0, 0, 1, 0, 0, 0, 0, 1})));
    CHECK_THAT(B_1H * one_2H, IsNear(matrix({0, 1, 0, 8,   //
                                             -1, 0, 0, -2,  //
                                             0, 0, 1, 0,    //
                                             0, 0, 0, 1})));
}

TEST_CASE("chaining poses composes rotations and offsets as (2.31)", "[homogeneous]") {
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Matrix3d R01 = random_rotation(random), R12 = random_rotation(random);
        const Eigen::Vector3d d01 = random.vector(), d12 = random.vector();
        CHECK_THAT(homogeneous(R01, d01) * homogeneous(R12, d12), IsNear(homogeneous(R01 * R12, R01 * d12 + d01)));
    }
}

TEST_CASE("homogeneous_inverse is (2.30) and inverts H from both sides", "[homogeneous]") {
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Matrix4d H = random_pose(random);
        const Eigen::Matrix3d R = H.topLeftCorner<3, 3>();
        const Eigen::Vector3d d = H.topRightCorner<3, 1>();
        const Eigen::Matrix4d inverse = homogeneous_inverse(H);
        CHECK(inverse == homogeneous(R.transpose(), -(R.transpose() * d)));
        CHECK_THAT(inverse * H, IsNear(Eigen::Matrix4d::Identity()));
        CHECK_THAT(H * inverse, IsNear(Eigen::Matrix4d::Identity()));
    }
}

TEST_CASE("skew(u) is S(u) (2.37): S(u) v = u x v, skew-symmetric, linear, and R S(u) R^T = S(R u)",
          "[homogeneous]") {
    // Formula collection: the unit vectors' matrices, printed.
    CHECK(skew(Eigen::Vector3d::UnitX()) == (Eigen::Matrix3d() << 0, 0, 0, 0, 0, -1, 0, 1, 0).finished());
    CHECK(skew(Eigen::Vector3d::UnitY()) == (Eigen::Matrix3d() << 0, 0, 1, 0, 0, 0, -1, 0, 0).finished());
    CHECK(skew(Eigen::Vector3d::UnitZ()) == (Eigen::Matrix3d() << 0, -1, 0, 1, 0, 0, 0, 0, 0).finished());
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Vector3d u = random.vector(), v = random.vector();
        const double alpha = random.uniform(-3, 3), beta = random.uniform(-3, 3);
        const Eigen::Matrix3d R = random_rotation(random);
        // Cross products of vectors up to 10 long reach 100: scale the tolerance with them.
        CHECK_THAT(skew(u) * v, IsNear(u.cross(v), 1e-12));
        CHECK(skew(u).transpose() == -skew(u));
        CHECK_THAT(skew(alpha * u + beta * v), IsNear(alpha * skew(u) + beta * skew(v), 1e-13));
        CHECK_THAT(R * skew(u) * R.transpose(), IsNear(skew(R * u), 1e-13));
        CHECK(vee(skew(u)) == u);
    }
}

TEST_CASE("Beispiel 2.3: dR/dangle R^T is S(axis) for the elementary rotations (2.38)-(2.40)", "[homogeneous]") {
    using Elementary = Eigen::Matrix3d (*)(double);
    const std::pair<Elementary, Eigen::Vector3d> rotations[] = {{rotation_x<double>, Eigen::Vector3d::UnitX()},
                                                                {rotation_y<double>, Eigen::Vector3d::UnitY()},
                                                                {rotation_z<double>, Eigen::Vector3d::UnitZ()}};
    constexpr double h = 1e-6;  // central difference: truncation O(h^2), rounding O(1e-16 / h)
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const double a = random.angle();
        for (const auto& [rotation, axis] : rotations) {
            const Eigen::Matrix3d derivative = (rotation(a + h) - rotation(a - h)) / (2 * h);
            CHECK_THAT(derivative * rotation(a).transpose(), IsNear(skew(axis), 1e-9));
        }
    }
}
