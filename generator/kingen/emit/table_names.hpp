// The fixed names of the tables at the end of a generated header, in C++ and C: stated here once for the
// emitters that declare them and for declared_names, which checks that no kernel takes one of them.
#pragma once

#include "kingen/ir/kernel.hpp"
#include "kingen/model/model.hpp"

#include <string>

namespace kingen::emit {

// C++, in the chain's namespace.
inline constexpr const char* cpp_kind_enum = "KernelKind";
inline constexpr const char* cpp_output_type = "KernelOutput";
inline constexpr const char* cpp_info_type = "KernelInfo";
inline constexpr const char* cpp_entry_type = "KernelEntry";
// The descriptor of every kernel: `kernels` in C++, <chain>_kernels in C.
inline constexpr const char* kernels_table = "kernels";

// C, each after the chain's prefix (c_name): ur5_kernel_kind, ur5_kind_pose, ur5_pose_function, ...
inline constexpr const char* c_kind_enum = "kernel_kind";
inline constexpr const char* c_output_type = "kernel_output";
inline constexpr const char* c_info_type = "kernel_info";
std::string c_kind_constant(ir::KernelKind kind);       // kind_pose
std::string c_function_type(ir::KernelKind kind);       // pose_function
std::string c_entry_type(ir::KernelKind kind);          // pose_entry
// The chain's prefix for macros: UR5 for ur5.
std::string c_macro_prefix(const model::Model& model);
// A macro named after the chain: the prefix and `name` in capitals, UR5_IK_TOOL0_BRANCHES for ik_tool0_branches.
std::string c_macro(const model::Model& model, const std::string& name);
// The macros of the kernel counts: UR5_KERNEL_COUNT, and per kind UR5_POSE_KERNEL_COUNT.
std::string c_kernel_count(const model::Model& model);
std::string c_kernel_count(const model::Model& model, ir::KernelKind kind);

// What a header with closed-form IK kernels declares besides them (emit/cpp_ik, emit/c_ik).
inline constexpr const char* cpp_ik_flags_type = "IkFlags";
inline constexpr const char* c_ik_flags_type = "ik_flags";         // after the chain's prefix: ur5_ik_flags
inline constexpr const char* c_collect_ik = "collect_ik_solutions";  // ur5_collect_ik_solutions
// The C kernels' helpers, the C++ detail:: functions of the same names (emit/cpp_ik): ur5_ik_atan2_by_octant, ...
inline constexpr const char* c_ik_atan2 = "ik_atan2_by_octant";
inline constexpr const char* c_ik_principal = "ik_principal";
inline constexpr const char* c_ik_fit_into = "ik_fit_into";
// Beside each kernel ik_tool0: ik_tool0_branches and ik_tool0_max_solutions (C: in capitals, as macros).
std::string ik_branches_name(const std::string& kernel);
std::string ik_max_solutions_name(const std::string& kernel);

// A descriptor's outputs, the same in both languages: {"H", 4, 4, 1}, ... up to ir::max_output_count(), the
// slots a kernel does not use spelled `empty`.
std::string descriptor_outputs(const ir::Kernel& kernel, const std::string& empty);

}  // namespace kingen::emit
