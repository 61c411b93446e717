#include "kingen/emit/cpp_tables.hpp"

#include "kingen/emit/cpp_types.hpp"
#include "kingen/emit/wrap_lines.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace kingen::emit {
namespace {

std::size_t max_outputs() {
    std::size_t n = 0;
    for (ir::KernelKind kind : ir::all_kinds) n = std::max(n, ir::signature(kind).outputs.size());
    return n;
}

std::string kind_enum() {
    std::string list;
    for (ir::KernelKind kind : ir::all_kinds) list += (list.empty() ? "" : ", ") + std::string(ir::signature(kind).name);
    return wrap_lines("enum class KernelKind { " + list + " };\n");
}

constexpr const char* descriptor_types = R"(
// One output of a kernel: its name in the signature and its shape (depth 1: a matrix).
struct KernelOutput {
    std::string_view name;
    int rows, cols, depth;
};

struct KernelInfo {
    std::string_view name;      // the function
    KernelKind kind;
    std::string_view target;    // its frame or point; empty for the loop kernels
    std::string_view variant;   // an orientation's parametrisation (zyz, rpy, quaternion, ...), else empty
    bool takes_velocity;        // a second argument qd
    int output_count;           // 1: returned; more: written to reference arguments in this order
    std::array<KernelOutput, @outputs@> outputs;
};
)";

std::string descriptor(const ir::Kernel& k) {
    std::string outputs;
    for (std::size_t i = 0; i < max_outputs(); ++i) {
        outputs += i ? ", " : "";
        outputs += i < k.outputs.size() ? fmt::format("{{\"{}\", {}, {}, 1}}", k.outputs[i].name, k.outputs[i].rows, k.outputs[i].cols)
                                        : "{}";
    }
    return fmt::format("    {{\"{}\", KernelKind::{}, \"{}\", \"{}\", {}, {}, {{{{{}}}}}}}", k.name(), ir::signature(k.kind).name,
                       k.target, k.variant, k.takes_velocity() ? "true" : "false", k.outputs.size(), outputs);
}

std::string descriptors(const std::vector<ir::Kernel>& kernels) {
    std::string types = descriptor_types;
    types.replace(types.find("@outputs@"), 9, std::to_string(max_outputs()));
    std::string out = "\n// What this header contains: every kernel, in the order written.\n" + kind_enum() + types;
    out += fmt::format("\ninline constexpr std::array<KernelInfo, {}> kernels = {{{{\n", kernels.size());
    for (std::size_t i = 0; i < kernels.size(); ++i) out += wrap_lines(descriptor(kernels[i]) + (i + 1 < kernels.size() ? ",\n" : "\n"));
    return out + "}};\n";
}

constexpr const char* entry_type = R"(
// A kernel of one of the tables below: its name, its frame or point, and the function for a scalar type.
template <class Function>
struct KernelEntry {
    std::string_view name;
    std::string_view target;
    Function* function;
};
)";

std::string table(ir::KernelKind kind, const std::vector<ir::Kernel>& kernels) {
    const std::string type = cpp_function_type_name(kind), name = std::string(ir::signature(kind).name) + "_kernels";
    std::vector<const ir::Kernel*> of_kind;
    for (const ir::Kernel& k : kernels)
        if (k.kind == kind) of_kind.push_back(&k);
    std::string out = wrap_lines(fmt::format("\ntemplate <class S = double>\nusing {} = {};\n", type, cpp_function_type(kind)));
    out += fmt::format("template <class S = double>\ninline constexpr std::array<KernelEntry<{}<S>>, {}> {} = {{{{", type,
                       of_kind.size(), name);
    for (std::size_t i = 0; i < of_kind.size(); ++i)
        out += fmt::format("{}\n    {{\"{}\", \"{}\", &{}<S>}}", i ? "," : "", of_kind[i]->name(), of_kind[i]->target,
                           of_kind[i]->name());
    return out + (of_kind.empty() ? "}};\n" : "\n}};\n");
}

}  // namespace

std::string cpp_tables(const model::Model& model, const std::vector<ir::Kernel>& kernels) {
    std::string out = descriptors(kernels) + entry_type + "\n// Every kernel of a kind, for choosing at run time.\n";
    for (ir::KernelKind kind : ir::all_kinds) {
        // The loop kernels' types need constraint_count, which only chains with loops declare.
        if (!ir::signature(kind).has_target && model.loops.empty()) continue;
        out += table(kind, kernels);
    }
    return out;
}

}  // namespace kingen::emit
