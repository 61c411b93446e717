// How generated C++ spells the types of kernels: matrix types from a kind's output signatures, function
// types for the tables, and signatures laid out one argument per line.
#pragma once

#include "kingen/ir/kernel_kind.hpp"

#include <string>
#include <vector>

namespace kingen::emit {

// "4", "dof" or "constraint_count".
std::string cpp_extent(const ir::Extent& extent);
// Eigen::Matrix<S, 6, dof>
std::string cpp_matrix_type(const ir::OutputSignature& output, const std::string& scalar = "S");
// One argument of a kernel: what it is for, its type and its name.
struct CppArgument {
    enum class Role { q, qd, output, params, singular };
    Role role;
    std::string type, name;
};
// The arguments of every kernel of `kind`, in order.
std::vector<CppArgument> cpp_arguments(ir::KernelKind kind, const std::string& scalar);
// The function type of every kernel of `kind`: Eigen::Matrix<S, 4, 4>(const Eigen::Matrix<S, dof, 1>&, const Params&) noexcept
std::string cpp_function_type(ir::KernelKind kind);
// PoseFunction, JacobianDotQdotFunction: the alias of that type in generated code; with `batch`, PoseBatchFunction
// for the kind's _batch functions.
std::string cpp_function_type_name(ir::KernelKind kind, bool batch = false);

// `head` and the arguments, one per line, aligned after the opening parenthesis; `tail` closes the list.
std::string signature(const std::string& head, const std::vector<std::string>& arguments, const std::string& tail);

}  // namespace kingen::emit
