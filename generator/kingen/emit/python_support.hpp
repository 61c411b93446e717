// The part of a generated Python binding that is the same for every chain: checking and converting NumPy arguments,
// calling a kernel at one configuration or many without the GIL, Params, the module's attributes. It reads the chain
// through `chain` (a namespace alias) and `module_name`, which the binding defines before it.
#pragma once

#include <string>

namespace kingen::emit {

// The C++ text, to stand inside namespace kingen_python.
std::string python_support();
// What a binding of a header with closed-form IK kernels adds, after python_support(): solving at one pose.
std::string python_ik_support();
// What a binding of a --simd header adds, after python_support(): evaluating N configurations by detail::Batch.
std::string python_batch_support();

}  // namespace kingen::emit
