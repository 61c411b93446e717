#include "kingen/emit/cpp_batch.hpp"

#include "kingen/emit/cpp_types.hpp"
#include "kingen/emit/wrap_lines.hpp"
#include "kingen/opt/op_count.hpp"

#include <fmt/format.h>

namespace kingen::emit {

bool batchable_kind(ir::KernelKind kind) {
    const ir::KindSignature& s = ir::signature(kind);
    return !s.reports_singular && s.inputs.size() == 1;
}

bool batchable(const model::Model& model, const ir::Kernel& k) {
    return model.dof() > 0 && batchable_kind(k.kind) && opt::count_ops(k).select == 0;
}

namespace {

std::vector<std::string> batch_arguments(ir::KernelKind kind, bool named) {
    const auto name = [&](const std::string& n) { return named ? " " + n : std::string(); };
    std::vector<std::string> out{"const Eigen::Matrix<double, dof, 1>*" + name("q")};
    for (const ir::OutputSignature& o : ir::signature(kind).outputs)
        out.push_back(cpp_matrix_type(o, "double") + "*" + name(std::string(o.name)));
    out.push_back("std::size_t" + name("count"));
    out.push_back("const Params&" + name("p = {}"));
    return out;
}

}  // namespace

std::string cpp_batch_function_type(ir::KernelKind kind) {
    return fmt::format("void({}) noexcept", fmt::join(batch_arguments(kind, false), ", "));
}

std::string cpp_batch_function(const ir::Kernel& k) {
    const std::vector<ir::OutputSignature>& outputs = ir::signature(k.kind).outputs;
    const bool returns = outputs.size() == 1;
    const std::vector<std::string> arguments = batch_arguments(k.kind, true);
    std::string out = wrap_lines(fmt::format("// {} at q[0], ..., q[count - 1], into {}[0], ...: SIMD across configurations.\n",
                                             k.name(), outputs[0].name)) +
                      signature("inline void " + ir::batch_name(k.name()) + "(", arguments, ") noexcept {\n");
    out += "    for (std::size_t i = 0; i < count; i += detail::Batch::size) {\n"
           "        const std::size_t n = std::min<std::size_t>(detail::Batch::size, count - i);\n"
           "        const Eigen::Matrix<detail::Batch, dof, 1> lanes = detail::gather(q + i, n);\n";
    if (returns) {
        out += wrap_lines(fmt::format("        detail::scatter({}<detail::Batch>(lanes, p), {}[i].data(), n);\n", k.name(),
                                      outputs[0].name));
    } else {
        std::string call = k.name() + "<detail::Batch>(lanes";
        for (const ir::OutputSignature& o : outputs) {
            out += fmt::format("        {} {}_lanes;\n", cpp_matrix_type(o, "detail::Batch"), o.name);
            call += fmt::format(", {}_lanes", o.name);
        }
        out += "        " + call + ", p);\n";
        for (const ir::OutputSignature& o : outputs) out += fmt::format("        detail::scatter({0}_lanes, {0}[i].data(), n);\n", o.name);
    }
    return out + "    }\n}\n";
}

}  // namespace kingen::emit
