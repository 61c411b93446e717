#include "kingen/emit/c_tables.hpp"

#include "kingen/emit/c_function.hpp"
#include "kingen/emit/table_names.hpp"
#include "kingen/emit/wrap_lines.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace kingen::emit {
namespace {

std::string descriptor_types(const model::Model& model) {
    std::vector<std::string> kinds;
    for (ir::KernelKind kind : ir::all_kinds) kinds.push_back(c_name(model, c_kind_constant(kind)));
    const std::string kind_enum = c_name(model, c_kind_enum);
    std::string out = wrap_lines(fmt::format("typedef enum {0} {{ {1} }} {0};\n", kind_enum, fmt::join(kinds, ", ")));
    out += fmt::format(R"(
// One output of a kernel: its name in the signature and its shape (depth 1: a matrix).
typedef struct {output} {{
    const char* name;
    int rows, cols, depth;
}} {output};

typedef struct {info} {{
    const char* name;      // the kernel; its function is {chain}_<name>
    {kind} kind;
    const char* target;    // its frame or point; empty for the loop kernels
    const char* variant;   // an orientation's parametrisation (zyz, rpy, quaternion, ...), else empty
    bool takes_velocity;   // an argument qd after q
    int output_count;      // the output arrays after q (and qd), in this order
    {output} outputs[{count}];
}} {info};
)", fmt::arg("output", c_name(model, c_output_type)), fmt::arg("info", c_name(model, c_info_type)), fmt::arg("chain", model.name),
                       fmt::arg("kind", kind_enum), fmt::arg("count", ir::max_output_count()));
    return out;
}

std::string descriptor(const model::Model& model, const ir::Kernel& k) {
    const std::string outputs = descriptor_outputs(k, "{\"\", 0, 0, 0}");  // spelled out: C++ warns of missing fields
    return fmt::format("    {{\"{}\", {}, \"{}\", \"{}\", {}, {}, {{{}}}}}", k.name(), c_name(model, c_kind_constant(k.kind)), k.target,
                       k.variant, k.takes_velocity() ? "true" : "false", k.outputs.size(), outputs);
}

std::string table(const model::Model& model, ir::KernelKind kind, const std::vector<const ir::Kernel*>& of_kind) {
    const std::string function = c_name(model, c_function_type(kind)), entry = c_name(model, c_entry_type(kind));
    std::string out =
        wrap_lines(fmt::format("\ntypedef void (*{})({});\n", function, fmt::join(c_arguments(model, kind, false), ", ")));
    out += fmt::format("typedef struct {0} {{\n    const char* name;\n    const char* target;\n    {1} function;\n}} {0};\n",
                       entry, function);
    out += fmt::format("#define {} {}\n", c_kernel_count(model, kind), of_kind.size());
    if (of_kind.empty()) return out;  // C has no empty arrays: the count says there is no table
    out += wrap_lines(fmt::format("static const {} {}[] = {{", entry, c_name(model, ir::table_name(kind))));
    for (std::size_t i = 0; i < of_kind.size(); ++i)
        out += wrap_lines(fmt::format("{}\n    {{\"{}\", \"{}\", {}}}", i ? "," : "", of_kind[i]->name(), of_kind[i]->target,
                                      c_name(model, of_kind[i]->name())));
    return out + "\n};\n";
}

}  // namespace

std::string c_tables(const model::Model& model, const std::vector<ir::Kernel>& kernels) {
    const std::string count = c_kernel_count(model);
    std::string out = "\n// What this header contains: every kernel, in the order written.\n" + descriptor_types(model);
    out += fmt::format("\n#define {} {}\nstatic const {} {}[{}] = {{\n", count, kernels.size(), c_name(model, c_info_type),
                       c_name(model, kernels_table), count);
    for (std::size_t i = 0; i < kernels.size(); ++i)
        out += wrap_lines(descriptor(model, kernels[i]) + (i + 1 < kernels.size() ? ",\n" : "\n"));
    out += "};\n\n// Every kernel of a kind, for choosing at run time; a kind without kernels has a count of 0 and no table.\n";
    for (ir::KernelKind kind : ir::all_kinds) out += table(model, kind, ir::of_kind(kernels, kind));
    return out;
}

}  // namespace kingen::emit
