#include "kingen/emit/cpp_tables.hpp"

#include "kingen/emit/cpp_batch.hpp"
#include "kingen/emit/cpp_types.hpp"
#include "kingen/emit/table_names.hpp"
#include "kingen/emit/wrap_lines.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

namespace kingen::emit {
namespace {

std::string kind_enum() {
    std::vector<std::string_view> names;
    for (ir::KernelKind kind : ir::all_kinds) names.push_back(ir::signature(kind).name);
    return wrap_lines(fmt::format("enum class {} {{ {} }};\n", cpp_kind_enum, fmt::join(names, ", ")));
}

std::string descriptor_types() {
    return fmt::format(R"(
// One output of a kernel: its name in the signature and its shape (depth 1: a matrix).
struct {output} {{
    std::string_view name;
    int rows, cols, depth;
}};

struct {info} {{
    std::string_view name;      // the function
    {kind} kind;
    std::string_view target;    // its frame or point; empty for the loop kernels
    std::string_view variant;   // an orientation's parametrisation (zyz, rpy, quaternion, ...), else empty
    bool takes_velocity;        // a second argument qd
    int output_count;           // 1: returned; more: written to reference arguments in this order
    std::array<{output}, {count}> outputs;
}};
)", fmt::arg("output", cpp_output_type), fmt::arg("info", cpp_info_type), fmt::arg("kind", cpp_kind_enum),
                       fmt::arg("count", ir::max_output_count()));
}

std::string descriptor(const ir::Kernel& k) {
    const std::string outputs = descriptor_outputs(k, "{}");
    return fmt::format("    {{\"{}\", {}::{}, \"{}\", \"{}\", {}, {}, {{{{{}}}}}}}", k.name(), cpp_kind_enum,
                       ir::signature(k.kind).name, k.target, k.variant, k.takes_velocity() ? "true" : "false", k.outputs.size(), outputs);
}

std::string descriptors(const std::vector<ir::Kernel>& kernels) {
    std::string out = "\n// What this header contains: every kernel, in the order written.\n" + kind_enum() + descriptor_types();
    out += fmt::format("\ninline constexpr std::array<{}, {}> {} = {{{{\n", cpp_info_type, kernels.size(), kernels_table);
    for (std::size_t i = 0; i < kernels.size(); ++i) out += wrap_lines(descriptor(kernels[i]) + (i + 1 < kernels.size() ? ",\n" : "\n"));
    return out + "}};\n";
}

std::string entry_type() {
    return fmt::format(R"(
// A kernel of one of the tables below: its name, its frame or point, and the function for a scalar type.
template <class Function>
struct {} {{
    std::string_view name;
    std::string_view target;
    Function* function;
}};
)", cpp_entry_type);
}

// `entries` as the initializer of a table of KernelEntry: {name, target, &function}, the function of the kernel
// (`batch` false, for scalar type S) or its _batch twin.
std::string entries(const std::vector<const ir::Kernel*>& kernels, bool batch) {
    std::string out;
    for (std::size_t i = 0; i < kernels.size(); ++i)
        out += wrap_lines(fmt::format("{}\n    {{\"{}\", \"{}\", &{}}}", i ? "," : "", kernels[i]->name(), kernels[i]->target,
                                      batch ? ir::batch_name(kernels[i]->name()) : kernels[i]->name() + "<S>"));
    return out + (kernels.empty() ? "}};\n" : "\n}};\n");
}

std::string table(ir::KernelKind kind, const std::vector<const ir::Kernel*>& of_kind) {
    const std::string type = cpp_function_type_name(kind), name = ir::table_name(kind);
    std::string out = wrap_lines(fmt::format("template <class S = double>\nusing {} = {};\n", type, cpp_function_type(kind)));
    return out + wrap_lines(fmt::format("template <class S = double>\ninline constexpr std::array<{}<{}<S>>, {}> {} = {{{{",
                                        cpp_entry_type, type, of_kind.size(), name) + entries(of_kind, false));
}

// --simd: the _batch functions of a kind, of the kernels that have one.
std::string batch_table(ir::KernelKind kind, const std::vector<const ir::Kernel*>& batched) {
    const std::string type = cpp_function_type_name(kind, true), name = ir::table_name(kind, true);
    std::string out = wrap_lines(fmt::format("using {} = {};\n", type, cpp_batch_function_type(kind)));
    return out + wrap_lines(fmt::format("inline constexpr std::array<{}<{}>, {}> {} = {{{{", cpp_entry_type, type, batched.size(), name) +
                            entries(batched, true));
}

}  // namespace

std::string cpp_tables(const model::Model& model, const std::vector<ir::Kernel>& kernels, bool simd) {
    std::string out = descriptors(kernels) + entry_type() + "\n// Every kernel of a kind, for choosing at run time";
    out += simd ? "; with its _batch function where it has one.\n" : ".\n";
    for (ir::KernelKind kind : ir::all_kinds) {
        const std::vector<const ir::Kernel*> of_kind = ir::of_kind(kernels, kind);
        std::vector<const ir::Kernel*> batched;
        std::copy_if(of_kind.begin(), of_kind.end(), std::back_inserter(batched),
                     [&](const ir::Kernel* k) { return batchable(model, *k); });
        out += (kind == ir::all_kinds.front() ? "" : "\n") + table(kind, of_kind);
        if (simd && batchable_kind(kind)) out += batch_table(kind, batched);
    }
    return out;
}

}  // namespace kingen::emit
