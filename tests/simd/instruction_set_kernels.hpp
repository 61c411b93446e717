// The UR5's --simd pose kernel as translation units compiled for different instruction sets see it.
#pragma once

#include <Eigen/Core>

#include "ur5_simd.hpp"

using UR5Pose = Eigen::Matrix4d (*)(const Eigen::Matrix<double, 6, 1>&, const ur5_simd::Params&) noexcept;

UR5Pose baseline_ur5_pose();  // instruction_set_baseline.cpp, x86-64 baseline
