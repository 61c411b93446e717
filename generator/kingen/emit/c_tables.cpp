#include "kingen/emit/c_tables.hpp"

#include "kingen/emit/c_function.hpp"
#include "kingen/emit/wrap_lines.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace kingen::emit {
namespace {

std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

std::string descriptor_types(const std::string& chain) {
    std::string kinds;
    for (ir::KernelKind kind : ir::all_kinds)
        kinds += fmt::format("{}{}_kind_{}", kinds.empty() ? "" : ", ", chain, ir::signature(kind).name);
    std::string out = wrap_lines(fmt::format("typedef enum {0}_kernel_kind {{ {1} }} {0}_kernel_kind;\n", chain, kinds));
    out += fmt::format(R"(
// One output of a kernel: its name in the signature and its shape (depth 1: a matrix).
typedef struct {0}_kernel_output {{
    const char* name;
    int rows, cols, depth;
}} {0}_kernel_output;

typedef struct {0}_kernel_info {{
    const char* name;      // the kernel; its function is {0}_<name>
    {0}_kernel_kind kind;
    const char* target;    // its frame or point; empty for the loop kernels
    const char* variant;   // an orientation's parametrisation (zyz, rpy, quaternion, ...), else empty
    bool takes_velocity;   // an argument qd after q
    int output_count;      // the output arrays after q (and qd), in this order
    {0}_kernel_output outputs[{1}];
}} {0}_kernel_info;
)", chain, ir::max_output_count());
    return out;
}

std::string descriptor(const model::Model& model, const ir::Kernel& k) {
    std::string outputs;
    for (std::size_t i = 0; i < ir::max_output_count(); ++i) {
        outputs += i ? ", " : "";
        outputs += i < k.outputs.size() ? fmt::format("{{\"{}\", {}, {}, 1}}", k.outputs[i].name, k.outputs[i].rows, k.outputs[i].cols)
                                        : "{\"\", 0, 0, 0}";  // spelled out: C++ warns of missing fields
    }
    return fmt::format("    {{\"{}\", {}_kind_{}, \"{}\", \"{}\", {}, {}, {{{}}}}}", k.name(), model.name, ir::signature(k.kind).name,
                       k.target, k.variant, k.takes_velocity() ? "true" : "false", k.outputs.size(), outputs);
}

std::string table(const model::Model& model, ir::KernelKind kind, const std::vector<const ir::Kernel*>& of_kind) {
    const std::string kind_name(ir::signature(kind).name), type = model.name + "_" + kind_name;
    std::string out =
        wrap_lines(fmt::format("\ntypedef void (*{}_function)({});\n", type, fmt::join(c_arguments(model, kind, false), ", ")));
    out += fmt::format("typedef struct {0}_entry {{\n    const char* name;\n    const char* target;\n    {0}_function function;\n}} {0}_entry;\n",
                       type);
    const std::string count = c_macro_prefix(model) + "_" + upper(kind_name) + "_KERNEL_COUNT";
    out += fmt::format("#define {} {}\n", count, of_kind.size());
    if (of_kind.empty()) return out;  // C has no empty arrays: the count says there is no table
    out += wrap_lines(fmt::format("static const {}_entry {}[] = {{", type, c_name(model, ir::table_name(kind))));
    for (std::size_t i = 0; i < of_kind.size(); ++i)
        out += wrap_lines(fmt::format("{}\n    {{\"{}\", \"{}\", {}}}", i ? "," : "", of_kind[i]->name(), of_kind[i]->target,
                                      c_name(model, of_kind[i]->name())));
    return out + "\n};\n";
}

}  // namespace

std::string c_macro_prefix(const model::Model& model) { return upper(model.name); }

std::string c_tables(const model::Model& model, const std::vector<ir::Kernel>& kernels) {
    const std::string count = c_macro_prefix(model) + "_KERNEL_COUNT";
    std::string out = "\n// What this header contains: every kernel, in the order written.\n" + descriptor_types(model.name);
    out += fmt::format("\n#define {} {}\nstatic const {}_kernel_info {}_kernels[{}] = {{\n", count, kernels.size(), model.name,
                       model.name, count);
    for (std::size_t i = 0; i < kernels.size(); ++i)
        out += wrap_lines(descriptor(model, kernels[i]) + (i + 1 < kernels.size() ? ",\n" : "\n"));
    out += "};\n\n// Every kernel of a kind, for choosing at run time; a kind without kernels has a count of 0 and no table.\n";
    for (ir::KernelKind kind : ir::all_kinds) {
        std::vector<const ir::Kernel*> of_kind;
        for (const ir::Kernel& k : kernels)
            if (k.kind == kind) of_kind.push_back(&k);
        out += table(model, kind, of_kind);
    }
    return out;
}

}  // namespace kingen::emit
