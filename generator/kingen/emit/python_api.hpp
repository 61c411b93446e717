// What the generated kernels are in Python, stated once for the extension module (python_module) and its stub
// (python_stub): each kernel's arguments, the shapes of its results and its docstring; the names of the module and
// of the parameters.
#pragma once

#include "kingen/ik/lower.hpp"
#include "kingen/ir/kernel.hpp"
#include "kingen/model/model.hpp"

#include <string>
#include <vector>

namespace kingen::emit {

// The module is named after the chain. Throws Error when Python cannot import a module of that name (a keyword),
// when it is a namespace the binding itself uses (pybind11, kingen_python), or when two parameters have one Python
// name (lambda and lambda_).
void check_python_names(const model::Model& model);

// A spec parameter's attribute of Params: its name, with '_' appended where that is a Python keyword (lambda_) or
// `self`.
std::string python_name(const std::string& identifier);

// `text` as valid UTF-8, each byte that is not part of a valid sequence as '?': a Python str cannot hold it.
std::string python_text(const std::string& text);

// A result's shape for one configuration as NumPy gives it: (rows, cols), or (rows,) where the kind's output has a
// single column (positions, angles, J̇·q̇, Φ).
std::vector<int> python_shape(const model::Model& model, const ir::OutputSignature& output);
// "(4, 4)"; with `batched` "(N, 4, 4)". "(3,)" for a vector.
std::string shape_text(const std::vector<int>& shape, bool batched);

// The arguments of every kernel of `kind`: q, qd where the kind reads joint velocities, and p.
std::vector<std::string> python_arguments(ir::KernelKind kind);
// Its results, in order: the kind's outputs, then `singular` where the kind reports one.
std::vector<std::string> python_results(ir::KernelKind kind);
inline constexpr const char* python_singular = "singular";

// A closed-form IK kernel (ik_<frame>) takes the pose H, the free joints' values where it has free joints, and p; it
// returns (q, singular): every solution as a row of q, and each one's singular flag.
inline constexpr const char* python_pose_argument = "H";
inline constexpr const char* python_free_argument = "free";
inline constexpr const char* python_solutions = "q";
std::vector<std::string> python_ik_arguments(const ik::IkKernel& ik);
// Its docstring: the call, what the C++ comment says it computes, the shapes it takes and gives.
std::string python_ik_docstring(const model::Model& model, const ik::IkKernel& ik);

// The kernel's docstring: its call, the summary of its C++ comment, the shapes it takes and gives. `batch` names
// the _batch function that evaluates N configurations (--simd), or is empty.
std::string python_docstring(const model::Model& model, const ir::Kernel& kernel, const std::string& batch);
std::string python_params_docstring(const model::Model& model);
std::string python_module_docstring(const model::Model& model);

}  // namespace kingen::emit
