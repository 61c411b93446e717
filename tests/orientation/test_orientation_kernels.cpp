// Generated orientation kernels against the runtime: the angles rebuild the generated pose's rotation,
// agree with the runtime's conversions, and report singular configurations without NaN.
#include "euler_zyz.hpp"
#include "panda.hpp"
#include "rpy.hpp"
#include "rpy_pose.hpp"
#include "ur5.hpp"

#include <kingen/rt/euler_angles.hpp>
#include <kingen/rt/quaternion.hpp>

#include <catch2/catch.hpp>

#include <random>

namespace {

using kingen::rt::EulerSequence;

template <int N>
Eigen::Matrix<double, N, 1> random_q(std::mt19937& rng, const std::array<double, N>& lower, const std::array<double, N>& upper) {
    Eigen::Matrix<double, N, 1> q;
    for (int i = 0; i < N; ++i) {
        const double lo = std::isfinite(lower[i]) ? lower[i] : -3.1, hi = std::isfinite(upper[i]) ? upper[i] : 3.1;
        q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    return q;
}

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

}  // namespace

TEST_CASE("Euler zyz, xyz, zyx and RPY kernels rebuild R and equal the runtime's angles", "[orientation][kernels]") {
    std::mt19937 rng(2024);
    double worst_rebuild = 0, worst_runtime = 0;
    for (int trial = 0; trial < 1000; ++trial) {
        {
            const auto q = random_q<3>(rng, euler_zyz::lower_limits, euler_zyz::upper_limits);
            const Eigen::Matrix3d R = euler_zyz::pose_body(q).topLeftCorner<3, 3>();
            bool singular = true;
            const Eigen::Vector3d a = euler_zyz::orientation_body_zyz(q, {}, &singular);
            CHECK_FALSE(singular);
            worst_rebuild = std::max(worst_rebuild, max_abs(kingen::rt::euler_rotation(EulerSequence::zyz, a) - R));
            worst_runtime = std::max(worst_runtime, max_abs(kingen::rt::euler_angles(R, EulerSequence::zyz).angles - a));
        }
        {
            const auto q = random_q<3>(rng, rpy::lower_limits, rpy::upper_limits);
            const Eigen::Matrix3d R = rpy::pose_body(q).topLeftCorner<3, 3>();
            const Eigen::Vector3d a = rpy::orientation_body_rpy(q);
            const auto runtime = kingen::rt::rpy_angles(R);
            worst_rebuild = std::max(worst_rebuild, max_abs(kingen::rt::rpy_rotation(a[0], a[1], a[2]) - R));
            worst_runtime = std::max(worst_runtime, max_abs(Eigen::Vector3d(runtime.roll, runtime.pitch, runtime.yaw) - a));
        }
        {
            const auto q = random_q<6>(rng, ur5::lower_limits, ur5::upper_limits);
            const Eigen::Matrix3d R = ur5::pose_tool0(q).topLeftCorner<3, 3>();
            const Eigen::Vector3d a = ur5::orientation_tool0_xyz(q);
            worst_rebuild = std::max(worst_rebuild, max_abs(kingen::rt::euler_rotation(EulerSequence::xyz, a) - R));
            worst_runtime = std::max(worst_runtime, max_abs(kingen::rt::euler_angles(R, EulerSequence::xyz).angles - a));
        }
        {
            const auto q = random_q<7>(rng, panda::lower_limits, panda::upper_limits);
            const Eigen::Matrix3d R = panda::pose_flange(q).topLeftCorner<3, 3>();
            const Eigen::Vector3d a = panda::orientation_flange_zyx(q);
            worst_rebuild = std::max(worst_rebuild, max_abs(kingen::rt::euler_rotation(EulerSequence::zyx, a) - R));
            worst_runtime = std::max(worst_runtime, max_abs(kingen::rt::euler_angles(R, EulerSequence::zyx).angles - a));
        }
    }
    WARN("largest |R(angles) - R| " << worst_rebuild << ", largest |angles - runtime| " << worst_runtime);
    CHECK(worst_rebuild < 1e-13);
    CHECK(worst_runtime < 1e-10);
}

TEST_CASE("quaternion (w >= 0) and axis-angle kernels equal the runtime's", "[orientation][kernels]") {
    std::mt19937 rng(7);
    double worst = 0;
    for (int trial = 0; trial < 1000; ++trial) {
        const auto q = random_q<6>(rng, ur5::lower_limits, ur5::upper_limits);
        const Eigen::Matrix3d R = ur5::pose_tool0(q).topLeftCorner<3, 3>();
        const Eigen::Vector4d g = ur5::orientation_tool0_quaternion(q);  // (w, x, y, z)
        const Eigen::Quaterniond r = kingen::rt::quaternion_from_rotation(R);
        CHECK(g[0] >= 0);
        worst = std::max(worst, max_abs(g - Eigen::Vector4d(r.w(), r.x(), r.y(), r.z())));

        const auto p = random_q<7>(rng, panda::lower_limits, panda::upper_limits);
        const Eigen::Matrix3d P = panda::pose_flange(p).topLeftCorner<3, 3>();
        bool singular = true;
        const Eigen::Vector4d aa = panda::orientation_flange_axis_angle(p, {}, &singular);  // (x, y, z, angle)
        CHECK_FALSE(singular);
        const kingen::rt::AxisAngle runtime = kingen::rt::axis_angle_from_rotation(P);
        worst = std::max(worst, max_abs(aa - Eigen::Vector4d(runtime.axis.x(), runtime.axis.y(), runtime.axis.z(), runtime.angle)));
    }
    WARN("largest deviation from the runtime " << worst);
    CHECK(worst < 1e-12);
}

TEST_CASE("at and near the singular set: a valid convention, flagged, never NaN", "[orientation][kernels]") {
    for (const double theta : {0.0, 1e-13, 1e-9, M_PI}) {
        const Eigen::Vector3d q(0.7, theta, -0.4);
        const Eigen::Matrix3d R = euler_zyz::pose_body(q).topLeftCorner<3, 3>();
        bool singular = false;
        const Eigen::Vector3d a = euler_zyz::orientation_body_zyz(q, {}, &singular);
        CAPTURE(theta);
        CHECK(a.allFinite());
        CHECK(singular == (std::abs(std::sin(theta)) < 1e-12));
        if (singular) CHECK(a[2] == 0);
        // Flagged within the tolerance band, the convention is off by about the distance to the singular set.
        CHECK(max_abs(kingen::rt::euler_rotation(EulerSequence::zyz, a) - R) < (singular ? 1e-12 : 1e-14));
    }
}

TEST_CASE("the slides' example: A gives back (0, 90 deg, 90 deg) with the free angle 0", "[orientation][kernels][lecture]") {
    bool singular = false;
    const Eigen::Vector3d a = rpy_pose::orientation_object_rpy(Eigen::Matrix<double, 0, 1>(), {}, &singular);
    CHECK(singular);
    CHECK(a[0] == 0);
    CHECK(a[1] == Approx(M_PI / 2).margin(1e-15));
    CHECK(a[2] == Approx(M_PI / 2).margin(1e-15));
}
