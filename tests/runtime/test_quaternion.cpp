// Tests of quaternion.hpp: Shepperd's R -> q (w >= 0, unit) including rotations by about pi, axis-angle
// with its undetermined axis at the identity, and dual-quaternion poses that compose like H1 H2.
#include "kingen/rt/quaternion.hpp"

#include "kingen/rt/homogeneous.hpp"
#include "kingen/rt/rotation.hpp"
#include "test_support.hpp"

#include <algorithm>
#include <cmath>

using namespace kingen::rt;
using kingen::rt::test::degrees;
using kingen::rt::test::IsNear;
using kingen::rt::test::pi;
using kingen::rt::test::Random;

namespace {

// (w, x, y, z), the order the lecture and the constructor use (coeffs() is (x, y, z, w)).
Eigen::Vector4d wxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

// q and -q are the same rotation: the distance between the two up to sign.
double distance_up_to_sign(const Eigen::Quaterniond& q1, const Eigen::Quaterniond& q2) {
    return std::min((q1.coeffs() - q2.coeffs()).cwiseAbs().maxCoeff(), (q1.coeffs() + q2.coeffs()).cwiseAbs().maxCoeff());
}

double max_error(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) { return (A - B).cwiseAbs().maxCoeff(); }

Eigen::Matrix4d random_pose(Random& random) {
    return homogeneous(rotation_about(random.unit_vector(), random.angle()), random.vector());
}

}  // namespace

TEST_CASE("Shepperd: R -> q -> R at random rotations, w >= 0, unit norm, as Eigen's up to sign", "[quaternion]") {
    Random random;
    double worst_reproduction = 0, worst_eigen = 0, worst_norm = 0;
    for (int trial = 0; trial < 1000; ++trial) {
        const Eigen::Vector3d u = random.unit_vector();
        const double angle = random.angle();
        const Eigen::Matrix3d R = rotation_about(u, angle);
        const Eigen::Quaterniond q = quaternion_from_rotation(R);
        CHECK(q.w() >= 0);
        worst_norm = std::max(worst_norm, std::abs(q.norm() - 1));
        worst_reproduction = std::max(worst_reproduction, max_error(rotation_from_quaternion(q), R));
        // Independent references: Eigen's own conversion and (cos(angle/2), sin(angle/2) u).
        worst_eigen = std::max(worst_eigen, distance_up_to_sign(q, Eigen::Quaterniond(R)));
        CHECK(distance_up_to_sign(q, Eigen::Quaterniond(Eigen::AngleAxisd(angle, u))) < 1e-14);
        CHECK_THAT(rotation_from_quaternion(q), IsNear(Eigen::Matrix3d(q.toRotationMatrix())));
    }
    CHECK(worst_norm <= 1e-15);
    CHECK(worst_reproduction <= 1e-14);
    CHECK(worst_eigen <= 1e-14);
}

TEST_CASE("Shepperd near and at rotations by pi (w small): every branch, w >= 0, R reproduced", "[quaternion]") {
    Random random;
    double worst = 0;
    for (double shortfall : {0.0, 1e-12, 1e-9, 1e-6, 1e-3}) {
        for (int trial = 0; trial < 200; ++trial) {
            // Axes near each coordinate axis exercise the x, y and z branches; random ones mix them.
            Eigen::Vector3d u = random.unit_vector();
            if (trial % 4 < 3) u = (Eigen::Vector3d::Unit(trial % 4) + 0.1 * random.unit_vector()).normalized();
            const double angle = pi - shortfall;
            const Eigen::Matrix3d R = rotation_about(u, angle);
            const Eigen::Quaterniond q = quaternion_from_rotation(R);
            CAPTURE(shortfall, u.transpose(), wxyz(q).transpose());
            CHECK(q.w() >= 0);
            CHECK(q.w() <= shortfall / 2 + 1e-15);  // cos(angle/2) = sin(shortfall/2)
            CHECK(std::abs(q.norm() - 1) <= 1e-15);
            worst = std::max(worst, max_error(rotation_from_quaternion(q), R));
            CHECK(distance_up_to_sign(q, Eigen::Quaterniond(Eigen::AngleAxisd(angle, u))) < 1e-14);
        }
    }
    CHECK(worst <= 1e-14);
    // Exactly pi, where w = 0: the component taken by the square root is positive.
    CHECK(wxyz(quaternion_from_rotation(Eigen::Vector3d(1, -1, -1).asDiagonal())) == Eigen::Vector4d(0, 1, 0, 0));
    CHECK(wxyz(quaternion_from_rotation(Eigen::Vector3d(-1, 1, -1).asDiagonal())) == Eigen::Vector4d(0, 0, 1, 0));
    CHECK(wxyz(quaternion_from_rotation(Eigen::Vector3d(-1, -1, 1).asDiagonal())) == Eigen::Vector4d(0, 0, 0, 1));
    Eigen::Matrix3d about_xy;  // by pi about (1, 1, 0)/sqrt(2): 2 u u^T - E
    about_xy << 0, 1, 0, 1, 0, 0, 0, 0, -1;
    CHECK_THAT(wxyz(quaternion_from_rotation(about_xy)), IsNear(Eigen::Vector4d(0, std::sqrt(0.5), std::sqrt(0.5), 0), 1e-15));
    CHECK(wxyz(quaternion_from_rotation(Eigen::Matrix3d::Identity())) == Eigen::Vector4d(1, 0, 0, 0));
}

TEST_CASE("rotation_from_quaternion: the rotation of q/|q| for any non-zero q", "[quaternion]") {
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Quaterniond q(random.uniform(-2, 2), random.uniform(-2, 2), random.uniform(-2, 2), random.uniform(-2, 2));
        const Eigen::Matrix3d R = rotation_from_quaternion(q);
        CHECK_THAT(R, IsNear(rotation_from_quaternion(q.normalized())));
        CHECK_THAT(R * R.transpose(), IsNear(Eigen::Matrix3d::Identity()));
        CHECK(R.determinant() == Approx(1.0).epsilon(0).margin(1e-14));
        // q v q* for the pure quaternion v.
        const Eigen::Vector3d v = random.vector();
        const Eigen::Quaterniond moved = q.normalized() * Eigen::Quaterniond(0, v.x(), v.y(), v.z()) * q.normalized().conjugate();
        CHECK_THAT(R * v, IsNear(moved.vec(), 1e-13));
    }
}

TEST_CASE("axis-angle: angle in [0, pi], the axis back (or its negative for negative angles), R reproduced", "[quaternion]") {
    Random random;
    double worst_reproduction = 0, worst_axis = 0, worst_angle = 0;
    for (int trial = 0; trial < 1000; ++trial) {
        const Eigen::Vector3d u = random.unit_vector();
        const double angle = random.uniform(1e-3, pi - 1e-3);
        const double sign = trial % 2 ? 1 : -1;  // a negative angle is the positive one about -u
        const Eigen::Matrix3d R = rotation_about(u, sign * angle);
        const AxisAngle r = axis_angle_from_rotation(R);
        CHECK_FALSE(r.axis_undetermined);
        CHECK(r.angle >= 0);
        CHECK(r.angle <= pi);
        worst_angle = std::max(worst_angle, std::abs(r.angle - angle));
        worst_axis = std::max(worst_axis, max_error(r.axis, sign * u));
        worst_reproduction = std::max(worst_reproduction, max_error(rotation_from_axis_angle(r), R));
        // Angles beyond pi come back as 2 pi - angle about -u.
        const AxisAngle beyond = axis_angle_from_rotation(rotation_about(u, 2 * pi - angle));
        CHECK(beyond.angle == Approx(angle).epsilon(0).margin(1e-13));
        CHECK_THAT(beyond.axis, IsNear(-u, 1e-12));
        // To and from quaternions, whose sign does not matter.
        const Eigen::Quaterniond q = quaternion_from_axis_angle(r);
        CHECK(distance_up_to_sign(q, quaternion_from_rotation(R)) < 1e-14);
        const AxisAngle from_negated = axis_angle_from_quaternion(Eigen::Quaterniond(-q.coeffs()));
        CHECK_THAT(from_negated.axis, IsNear(r.axis, 1e-14));
        CHECK(from_negated.angle == Approx(r.angle).epsilon(0).margin(1e-14));
    }
    CHECK(worst_reproduction <= 1e-14);
    // Axis and angle are as well-conditioned as 1/sin(angle / 2) allows, at least 1/5e-4 here.
    CHECK(worst_axis <= 1e-12);
    CHECK(worst_angle <= 1e-12);
}

TEST_CASE("axis-angle at and near angle 0 and at pi", "[quaternion]") {
    // The identity: every axis serves; the x axis and angle 0 are returned, flagged.
    const AxisAngle identity = axis_angle_from_rotation(Eigen::Matrix3d::Identity());
    CHECK(identity.axis_undetermined);
    CHECK(identity.axis == Eigen::Vector3d::UnitX());
    CHECK(identity.angle == 0.0);
    Random random;
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Vector3d u = random.unit_vector();
        // Below the tolerance (sin(angle / 2) = 5e-14 < 1e-12): flagged, and R off only by the angle.
        const Eigen::Matrix3d tiny = rotation_about(u, 1e-13);
        const AxisAngle flagged = axis_angle_from_rotation(tiny);
        CHECK(flagged.axis_undetermined);
        CHECK(flagged.axis == Eigen::Vector3d::UnitX());
        CHECK(flagged.angle == 0.0);
        CHECK_THAT(rotation_from_axis_angle(flagged), IsNear(tiny, 2e-13));
        // Above it (1e-9): regular, and the axis still to about rounding / sin(angle / 2).
        const Eigen::Matrix3d small = rotation_about(u, 1e-9);
        const AxisAngle regular = axis_angle_from_rotation(small);
        CHECK_FALSE(regular.axis_undetermined);
        CHECK(regular.angle == Approx(1e-9).epsilon(1e-6));
        CHECK_THAT(regular.axis, IsNear(u, 1e-6));
        CHECK_THAT(rotation_from_axis_angle(regular), IsNear(small, 1e-15));
        // Exactly pi: the axis up to sign.
        const AxisAngle half_turn = axis_angle_from_rotation(rotation_about(u, pi));
        CHECK(half_turn.angle == Approx(pi).epsilon(0).margin(1e-15));
        CHECK(std::min(max_error(half_turn.axis, u), max_error(half_turn.axis, -u)) < 1e-15);
        CHECK_THAT(rotation_from_axis_angle(half_turn), IsNear(rotation_about(u, pi), 1e-15));
    }
}

TEST_CASE("dual quaternions: H <-> q_r + eps q_d with q_d = t q_r / 2, unit, points moved like H", "[quaternion]") {
    Random random;
    double worst_round_trip = 0, worst_point = 0;
    for (int trial = 0; trial < 1000; ++trial) {
        const Eigen::Matrix4d H = random_pose(random);
        const DualQuaternion pose = dual_quaternion_from_homogeneous(H);
        const Eigen::Vector3d t = H.topRightCorner<3, 1>();
        CHECK(distance_up_to_sign(pose.real, quaternion_from_rotation(H.topLeftCorner<3, 3>())) == 0.0);
        // q_d = 1/2 t q_r, the Hamilton product written out: 1/2 (-t . v, w t + t x v).
        const Eigen::Vector3d v = pose.real.vec();
        const double w = pose.real.w();
        const Eigen::Vector4d expected_dual(-0.5 * t.dot(v), 0.5 * (w * t + t.cross(v)).x(), 0.5 * (w * t + t.cross(v)).y(),
                                            0.5 * (w * t + t.cross(v)).z());
        CHECK_THAT(wxyz(pose.dual), IsNear(expected_dual, 1e-14));
        // A unit dual quaternion: |q_r| = 1 and q_r . q_d = 0.
        CHECK(std::abs(pose.real.norm() - 1) <= 1e-15);
        CHECK(std::abs(pose.real.coeffs().dot(pose.dual.coeffs())) <= 1e-14);
        worst_round_trip = std::max(worst_round_trip, max_error(homogeneous_from_dual_quaternion(pose), H));
        const Eigen::Vector3d p = random.vector();
        const Eigen::Vector4d moved = H * Eigen::Vector4d(p.x(), p.y(), p.z(), 1);
        worst_point = std::max(worst_point, max_error(transform_point(pose, p), moved.head<3>()));
    }
    // Translations and points up to 10 (17 long): a few ulps of 20.
    CHECK(worst_round_trip <= 1e-13);
    CHECK(worst_point <= 1e-13);
}

TEST_CASE("dual quaternions compose like H1 H2 and invert like (2.30)", "[quaternion]") {
    Random random;
    double worst_product = 0;
    for (int trial = 0; trial < 1000; ++trial) {
        const Eigen::Matrix4d H1 = random_pose(random), H2 = random_pose(random), H3 = random_pose(random);
        const DualQuaternion D1 = dual_quaternion_from_homogeneous(H1), D2 = dual_quaternion_from_homogeneous(H2),
                             D3 = dual_quaternion_from_homogeneous(H3);
        // The product's w may be negative: q and -q give the same pose.
        worst_product = std::max(worst_product, max_error(homogeneous_from_dual_quaternion(D1 * D2), H1 * H2));
        CHECK_THAT(homogeneous_from_dual_quaternion(D1 * D2 * D3), IsNear(H1 * H2 * H3, 1e-12));
        const Eigen::Vector3d p = random.vector();
        CHECK_THAT(transform_point(D1 * D2, p), IsNear(transform_point(D1, transform_point(D2, p)), 1e-12));
        // (2.30) and D D^-1 = 1.
        CHECK_THAT(homogeneous_from_dual_quaternion(dual_quaternion_inverse(D1)), IsNear(homogeneous_inverse(H1), 1e-13));
        const DualQuaternion one = D1 * dual_quaternion_inverse(D1);
        CHECK_THAT(wxyz(one.real), IsNear(Eigen::Vector4d(1, 0, 0, 0), 1e-15));
        CHECK_THAT(wxyz(one.dual), IsNear(Eigen::Vector4d::Zero(), 1e-14));
    }
    // Translations up to 10, composed: a few ulps of 30.
    CHECK(worst_product <= 1e-12);
}

TEST_CASE("slides' chained example as dual quaternions: ((3,3,0), Rz(90)) then ((-5,-5,0), Rz(-180))", "[quaternion]") {
    const Eigen::Matrix4d H1 = homogeneous(rotation_z(90 * degrees), Eigen::Vector3d(3, 3, 0));
    const Eigen::Matrix4d H2 = homogeneous(rotation_z(-180 * degrees), Eigen::Vector3d(-5, -5, 0));
    Eigen::Matrix4d printed;  // BKS_2 H
    printed << 0, 1, 0, 8,  //
        -1, 0, 0, -2,       //
        0, 0, 1, 0,         //
        0, 0, 0, 1;
    const DualQuaternion D = dual_quaternion_from_homogeneous(H1) * dual_quaternion_from_homogeneous(H2);
    CHECK_THAT(homogeneous_from_dual_quaternion(D), IsNear(printed));
    // The composite rotation is by -90 deg about z: q_r = +-(cos 45 deg, 0, 0, -sin 45 deg).
    CHECK(distance_up_to_sign(D.real, Eigen::Quaterniond(std::sqrt(0.5), 0, 0, -std::sqrt(0.5))) < 1e-15);
    CHECK_THAT(transform_point(D, Eigen::Vector3d::Zero()), IsNear(Eigen::Vector3d(8, -2, 0)));
}
