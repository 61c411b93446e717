// Derives, optimises and counts every kernel.
#include "kingen/opt/kernel_counts.hpp"

#include "kingen/derive/kernels.hpp"
#include "kingen/opt/dead_code.hpp"
#include "kingen/opt/passes.hpp"

namespace kingen::opt {

std::vector<std::pair<std::string, OpCount>> kernel_counts(const model::Model& model, bool unoptimised) {
    std::vector<std::pair<std::string, OpCount>> rows;
    for (ir::Kernel& k : derive::all_kernels(model)) {
        const ir::Kernel final = unoptimised ? remove_dead_code(std::move(k)) : optimise(std::move(k));
        rows.emplace_back(final.name(), count_ops(final));
    }
    return rows;
}

}  // namespace kingen::opt
