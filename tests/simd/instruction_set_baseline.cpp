// Compiled for the x86-64 baseline inside simd_tests (compiled for this machine): the UR5's --simd pose kernel as
// this translation unit sees it, for test_instruction_sets.cpp.
#include "instruction_set_kernels.hpp"

#include "ur5_simd.hpp"

UR5Pose baseline_ur5_pose() { return &ur5_simd::pose_tool0<double>; }
