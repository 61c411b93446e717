// Emits the generated C++ header: one Eigen-typed, noexcept, allocation-free function template per kernel.
#pragma once

#include "kingen/derive/kernel.hpp"
#include "kingen/model/model.hpp"

#include <string>
#include <vector>

namespace kingen::emit {

// The whole header `<model.name>.hpp`, byte-identical for identical input.
std::string cpp_header(const model::Model& model, const std::vector<derive::Kernel>& kernels);

}  // namespace kingen::emit
