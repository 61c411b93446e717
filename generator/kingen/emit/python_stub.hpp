// Emits the type stub `<name>.pyi` of the Python module (kingen generate --lang python), so that editors and type
// checkers know its functions, their arguments and docstrings, Params and the module's attributes.
#pragma once

#include "kingen/ik/lower.hpp"
#include "kingen/ir/kernel.hpp"
#include "kingen/model/model.hpp"

#include <string>
#include <vector>

namespace kingen::emit {

// The file it is written to: <model.name>.pyi, which Python's tools find beside the module.
std::string python_stub_file(const model::Model& model);

// The whole stub, byte-identical for identical input; `simd` as for python_module (the docstrings name the _batch
// functions), `iks` as for python_module.
std::string python_stub(const model::Model& model, const std::vector<ir::Kernel>& kernels, bool simd,
                        const std::vector<ik::IkKernel>& iks = {});

}  // namespace kingen::emit
