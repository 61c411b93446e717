// Whether a generated header says what it contains: its descriptor `kernels` equals the generator's list of the
// spec's kernels (derive::all_kernels), field by field and in order, and its per-kind tables hold exactly the
// descriptor's kernels of their kind, so no kernel is missing from a table and no table lists a stray one.
// Kin as in kernel_checker.hpp; used for the plain headers (tests/kernels) and the --simd ones (tests/simd).
#pragma once

#include "kernel_tables.hpp"

#include "kingen/derive/kernels.hpp"
#include "kingen/ir/kernel_kind.hpp"

#include <catch2/catch.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace kingen::kernel_tests {

// The name of the header's kind `kind` (a value of its KernelKind): the name of the table of that kind, or "" if
// there is none.
template <class Tables, class Kind>
std::string kind_name(Kind kind) {
    std::string name;
    for_each_table<Tables>([&](const auto& table) {
        if (table.kind == kind) name = table.name;
    });
    return name;
}

// "name of target", to compare tables and descriptors entry by entry with readable messages.
inline std::string name_and_target(std::string_view name, std::string_view target) {
    return std::string(name) + " of " + std::string(target);
}

template <class Kin>
void check_descriptor(const std::string& spec) {
    using Tables = typename Kin::template Tables<double>;
    const model::Model m = load_model<Kin>(spec);
    const std::vector<ir::Kernel> expected = derive::all_kernels(m);
    const auto& kernels = Kin::kernels;
    REQUIRE(kernels.size() == expected.size());
    for (std::size_t i = 0; i < kernels.size(); ++i) {
        const auto& d = kernels[i];
        const ir::Kernel& k = expected[i];
        INFO("kernel " << i << ", " << k.name());
        CHECK(d.name == k.name());
        CHECK(kind_name<Tables>(d.kind) == ir::signature(k.kind).name);
        CHECK(d.target == k.target);
        CHECK(d.variant == k.variant);
        CHECK(d.takes_velocity == k.takes_velocity());
        REQUIRE(d.output_count == static_cast<int>(k.outputs.size()));
        for (std::size_t j = 0; j < d.outputs.size(); ++j) {
            INFO("output " << j);
            const auto& o = d.outputs[j];
            if (j < k.outputs.size()) {
                CHECK(o.name == k.outputs[j].name);
                CHECK(o.rows == k.outputs[j].rows);
                CHECK(o.cols == k.outputs[j].cols);
                CHECK(o.depth == 1);
            } else {  // the slots past output_count stay empty
                CHECK(o.name.empty());
                CHECK(o.rows + o.cols + o.depth == 0);
            }
        }
    }

    std::vector<std::string> kinds;
    std::size_t tabulated = 0;
    for_each_table<Tables>([&](const auto& table) {
        INFO("table " << table.name << "_kernels");
        kinds.emplace_back(table.name);
        std::vector<std::string> listed, described;
        for (const auto& entry : table.entries) listed.push_back(name_and_target(entry.name, entry.target));
        for (const auto& d : kernels)
            if (d.kind == table.kind) described.push_back(name_and_target(d.name, d.target));
        CHECK(listed == described);
        tabulated += table.entries.size();
    });
    // With the above: every kernel is in the table of its kind.
    CHECK(tabulated == kernels.size());
    // The tables visited are those of every kind, in the generator's order.
    std::vector<std::string> all;
    for (const ir::KernelKind kind : ir::all_kinds) all.emplace_back(ir::signature(kind).name);
    CHECK(kinds == all);
}

}  // namespace kingen::kernel_tests
