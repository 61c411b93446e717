// Translation units compiled for different instruction sets link different --simd kernels (an inline namespace
// per set), so that each runs the code it was compiled for: one set's code for all would write past the other's
// SinCos arrays, or fault on a machine without its instructions.
#include "instruction_set_kernels.hpp"

#include "ur5.hpp"

#include <catch2/catch.hpp>

TEST_CASE("a baseline and a native translation unit each keep their own --simd kernel", "[simd]") {
    const UR5Pose native = &ur5_simd::pose_tool0<double>;
    const UR5Pose baseline = baseline_ur5_pose();
    CHECK(native != baseline);
    const Eigen::Matrix<double, 6, 1> q(0.3, -1.2, 2.0, 0.4, -0.8, 1.5);
    const Eigen::Matrix4d expected = ur5::pose_tool0(q);
    CHECK((native(q, {}) - expected).cwiseAbs().maxCoeff() <= 1e-15);
    CHECK((baseline(q, {}) - expected).cwiseAbs().maxCoeff() <= 1e-15);
}
