// The tables at the end of a generated C header: <chain>_kernels, a descriptor of every kernel (name, kind,
// target, output shapes) as in the C++ header, and per kind present a table of its functions.
#pragma once

#include "kingen/emit/table_names.hpp"
#include "kingen/ir/kernel.hpp"
#include "kingen/model/model.hpp"

#include <string>
#include <vector>

namespace kingen::emit {

std::string c_tables(const model::Model& model, const std::vector<ir::Kernel>& kernels);

}  // namespace kingen::emit
