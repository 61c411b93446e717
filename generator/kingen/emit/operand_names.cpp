// The names of a kernel's operands in generated code; only the inputs the kernel reads are looked at, so that
// naming costs the kernel's size and not the chain's (a 1,000-joint chain has 1,000 pose kernels).
#include "kingen/emit/operand_names.hpp"

#include "kingen/symbolic/constant.hpp"
#include "kingen/symbolic/temporary.hpp"

#include <fmt/format.h>

#include <unordered_set>

namespace kingen::emit {
namespace {

// The serial numbers of the symbols the kernel reads.
std::unordered_set<unsigned> used_serials(const ir::Kernel& kernel) {
    symbolic::SymbolSet used;
    for (const ir::Step& s : kernel.steps) symbolic::collect_symbols(s.rhs, used);
    for (const ir::Output& o : kernel.outputs)
        for (const GiNaC::ex& e : o.entries) symbolic::collect_symbols(e, used);
    if (!kernel.flag.is_zero()) symbolic::collect_symbols(kernel.flag, used);
    std::unordered_set<unsigned> out;
    for (const GiNaC::ex& s : used) out.insert(symbolic::serial(GiNaC::ex_to<GiNaC::symbol>(s)));
    return out;
}

bool in(const std::unordered_set<unsigned>& used, const GiNaC::symbol& s) { return used.count(symbolic::serial(s)) > 0; }

}  // namespace

SymbolNames operand_names(const model::Model& model, const ir::Kernel& kernel, const OperandSpelling& spelling) {
    SymbolNames names = temporary_names(kernel);
    const std::unordered_set<unsigned> used = used_serials(kernel);
    for (int i = 0; i < model.dof(); ++i) {
        if (in(used, model.joints[i].symbol)) names[model.joints[i].symbol] = fmt::format("q[{}]", i);
        if (in(used, model.joints[i].velocity)) names[model.joints[i].velocity] = fmt::format("qd[{}]", i);
    }
    for (const model::Parameter& p : model.parameters)
        if (in(used, p.symbol)) names[p.symbol] = fmt::format(fmt::runtime(spelling.parameter), p.name);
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

Reads reads(const model::Model& model, const ir::Kernel& kernel) {
    const std::unordered_set<unsigned> used = used_serials(kernel);
    Reads r;
    if (kernel.base) {
        r.q = r.p = true;
        r.qd = ir::signature(kernel.base->kind).inputs.size() > 1;
    }
    for (const model::Joint& j : model.joints) {
        r.q = r.q || in(used, j.symbol);
        r.qd = r.qd || in(used, j.velocity);
    }
    for (const model::Parameter& p : model.parameters) r.p = r.p || in(used, p.symbol);
    return r;
}

}  // namespace kingen::emit
