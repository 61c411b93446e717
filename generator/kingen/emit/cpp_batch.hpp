// `<kernel>_batch` (--simd): a kernel at many configurations, detail::Batch::size of them per evaluation.
#pragma once

#include "kingen/ir/kernel.hpp"
#include "kingen/model/model.hpp"

#include <string>

namespace kingen::emit {

// Whether a kernel gets a batch twin: the chain has joints, and the kernel no selects (a batch has no single
// truth value), no singular flag and no joint velocities.
bool batchable(const model::Model& model, const ir::Kernel& kernel);
// Whether kernels of `kind` can have one: no singular flag, no joint velocities.
bool batchable_kind(ir::KernelKind kind);

std::string cpp_batch_function(const ir::Kernel& kernel);
// The type of the batch functions of `kind`, for the tables.
std::string cpp_batch_function_type(ir::KernelKind kind);

}  // namespace kingen::emit
