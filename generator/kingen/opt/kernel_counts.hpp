// The operation counts of every kernel `kingen generate` writes, in the header's order (kingen stats, kingen report).
#pragma once

#include "kingen/model/model.hpp"
#include "kingen/opt/op_count.hpp"

#include <string>
#include <utility>
#include <vector>

namespace kingen::opt {

// (kernel name, counts) after the opt passes, or with `unoptimised` as derived (dead steps still dropped: they would
// never reach the compiler's output either).
std::vector<std::pair<std::string, OpCount>> kernel_counts(const model::Model& model, bool unoptimised = false);

}  // namespace kingen::opt
