// The names of a kernel's operands in generated code; only the inputs the kernel reads are looked at, so that
// naming costs the kernel's size and not the chain's (a 1,000-joint chain has 1,000 pose kernels).
#include "kingen/emit/operand_names.hpp"

#include "kingen/symbolic/constant.hpp"

#include <fmt/format.h>

namespace kingen::emit {
namespace {

using symbolic::contains;

// The symbols the kernel reads.
symbolic::SerialSet used_serials(const ir::Kernel& kernel) {
    symbolic::SerialSet used;
    for (const ir::Step& s : kernel.steps) symbolic::collect_serials(s.rhs, used);
    for (const ir::Output& o : kernel.outputs)
        for (const GiNaC::ex& e : o.entries) symbolic::collect_serials(e, used);
    if (!kernel.flag.is_zero()) symbolic::collect_serials(kernel.flag, used);
    return used;
}

}  // namespace

SymbolNames operand_names(const model::Model& model, const ir::Kernel& kernel, const OperandSpelling& spelling) {
    SymbolNames names = temporary_names(kernel);
    const symbolic::SerialSet used = used_serials(kernel);
    for (int i = 0; i < model.dof(); ++i) {
        if (contains(used, model.joints[i].symbol)) names[model.joints[i].symbol] = fmt::format("q[{}]", i);
        if (contains(used, model.joints[i].velocity)) names[model.joints[i].velocity] = fmt::format("qd[{}]", i);
    }
    for (const model::Parameter& p : model.parameters)
        if (contains(used, p.symbol)) names[p.symbol] = fmt::format(fmt::runtime(spelling.parameter), p.name);
    names[ir::precision()] = spelling.precision;
    if (kernel.base) {
        const ir::OutputSignature& result = ir::signature(kernel.base->kind).outputs[0];
        const int rows = result.rows.number, cols = result.cols.number;
        for (int i = 0; i < rows; ++i)
            for (int j = 0; j < cols; ++j)
                names[kernel.base->entries[i * cols + j]] =
                    fmt::format(fmt::runtime(spelling.base_entry), base_variable(*kernel.base), i, j, i + rows * j);
    }
    return names;
}

std::string base_variable(const ir::Base& base) {
    return std::string(ir::signature(base.kind).outputs[0].name) + "_" + base.target;
}

std::string base_inputs(const ir::Base& base) {
    std::string out;
    for (const ir::Input input : ir::signature(base.kind).inputs) out += input == ir::Input::q ? "q, " : "qd, ";
    return out;
}

Reads reads(const model::Model& model, const ir::Kernel& kernel) {
    const symbolic::SerialSet used = used_serials(kernel);
    Reads r;
    if (kernel.base) {
        r.q = r.p = true;
        r.qd = ir::signature(kernel.base->kind).inputs.size() > 1;
    }
    for (const model::Joint& j : model.joints) {
        r.q = r.q || contains(used, j.symbol);
        r.qd = r.qd || contains(used, j.velocity);
    }
    for (const model::Parameter& p : model.parameters) r.p = r.p || contains(used, p.symbol);
    return r;
}

}  // namespace kingen::emit
