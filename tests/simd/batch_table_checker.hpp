// Whether a --simd header's _batch tables (<kind>_batch_kernels) list exactly the kernels that have a _batch
// function: those emit::batchable holds for once optimised, as `kingen generate` decides, by kind and in order.
#pragma once

#include "descriptor_checker.hpp"

#include "kingen/derive/kernels.hpp"
#include "kingen/emit/cpp_batch.hpp"
#include "kingen/ir/kernel_kind.hpp"
#include "kingen/model/build.hpp"
#include "kingen/opt/passes.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <string>
#include <vector>

namespace kingen::simd_tests {

using kernel_tests::name_and_target;

// Batch: the header's batch tables (KINGEN_TEST_BATCH_HEADER).
template <class Batch>
void check_batch_tables(const std::string& spec) {
    const model::Model m = model::load(spec);
    std::map<std::string, std::vector<std::string>> batchable;  // by kind: "name of target" in the header's order
    for (const ir::Kernel& k : derive::all_kernels(m)) {
        const ir::Kernel o = opt::optimise(k);
        if (emit::batchable(m, o))
            batchable[std::string(ir::signature(o.kind).name)].push_back(name_and_target(o.name(), o.target));
    }
    std::vector<std::string> kinds;
    kernel_tests::for_each_batch_table<Batch>([&](const auto& table) {
        INFO("table " << table.name << "_batch_kernels");
        kinds.emplace_back(table.name);
        std::vector<std::string> listed;
        for (const auto& entry : table.entries) listed.push_back(name_and_target(entry.name, entry.target));
        CHECK(listed == batchable[std::string(table.name)]);
        batchable.erase(std::string(table.name));
    });
    // No batchable kernel is of a kind without a table.
    for (const auto& [kind, kernels] : batchable) {
        INFO("kind " << kind);
        CHECK(kernels.empty());
    }
    // The tables visited are those of every kind that can have _batch functions, in the generator's order.
    std::vector<std::string> all;
    for (const ir::KernelKind kind : ir::all_kinds)
        if (emit::batchable_kind(kind)) all.emplace_back(ir::signature(kind).name);
    CHECK(kinds == all);
}

}  // namespace kingen::simd_tests
