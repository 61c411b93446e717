#include "kingen/emit/cpp_batch.hpp"

#include "kingen/emit/cpp_types.hpp"
#include "kingen/opt/op_count.hpp"

#include <fmt/format.h>

namespace kingen::emit {

bool batchable(const model::Model& model, const ir::Kernel& k) {
    return model.dof() > 0 && !ir::signature(k.kind).reports_singular && !k.takes_velocity() && opt::count_ops(k).select == 0;
}

std::string cpp_batch_function(const ir::Kernel& k) {
    const std::vector<ir::OutputSignature>& outputs = ir::signature(k.kind).outputs;
    const bool returns = outputs.size() == 1;
    std::vector<std::string> arguments{"const Eigen::Matrix<double, dof, 1>* q"};
    for (const ir::OutputSignature& o : outputs) arguments.push_back(cpp_matrix_type(o, "double") + "* " + std::string(o.name));
    arguments.push_back("std::size_t count");
    arguments.push_back("const Params& p = {}");
    std::string out = fmt::format("// {} at q[0], ..., q[count - 1], into {}[0], ...: SIMD across configurations.\n",
                                  k.name(), outputs[0].name) +
                      signature("inline void " + k.name() + "_batch(", arguments, ") noexcept {\n");
    out += "    for (std::size_t i = 0; i < count; i += detail::Batch::size) {\n"
           "        const std::size_t n = std::min<std::size_t>(detail::Batch::size, count - i);\n"
           "        const Eigen::Matrix<detail::Batch, dof, 1> lanes = detail::gather(q + i, n);\n";
    if (returns) {
        out += fmt::format("        detail::scatter({}<detail::Batch>(lanes, p), {} + i, n);\n", k.name(), outputs[0].name);
    } else {
        std::string call = k.name() + "<detail::Batch>(lanes";
        for (const ir::OutputSignature& o : outputs) {
            out += fmt::format("        {} {}_lanes;\n", cpp_matrix_type(o, "detail::Batch"), o.name);
            call += fmt::format(", {}_lanes", o.name);
        }
        out += "        " + call + ", p);\n";
        for (const ir::OutputSignature& o : outputs) out += fmt::format("        detail::scatter({0}_lanes, {0} + i, n);\n", o.name);
    }
    return out + "    }\n}\n";
}

}  // namespace kingen::emit
