// Emits the Python extension module `<name>_py.cpp` (kingen generate --lang python): a pybind11 binding of every
// kernel of the C++ header <name>.hpp for NumPy arrays, one configuration or N at once (a closed-form IK kernel: one
// pose), made from the kernels' descriptors and signatures alone (the IK kernels': ik::IkKernel).
#pragma once

#include "kingen/ik/lower.hpp"
#include "kingen/ir/kernel.hpp"
#include "kingen/model/model.hpp"

#include <string>
#include <vector>

namespace kingen::emit {

// The file it is written to: <model.name>_py.cpp.
std::string python_module_file(const model::Model& model);

// The whole source, byte-identical for identical input. With `simd` the header it includes was generated with
// --simd, and N configurations are computed SIMD across them, as the _batch functions do, where a kernel has one.
// `iks`, the header's closed-form IK kernels, are bound for one pose H each.
std::string python_module(const model::Model& model, const std::vector<ir::Kernel>& kernels, bool simd,
                          const std::vector<ik::IkKernel>& iks = {});

}  // namespace kingen::emit
