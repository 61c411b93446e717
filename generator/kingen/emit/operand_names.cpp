#include "kingen/emit/operand_names.hpp"

#include "kingen/symbolic/constant.hpp"

#include <fmt/format.h>

namespace kingen::emit {

SymbolNames operand_names(const model::Model& model, const ir::Kernel& kernel, const OperandSpelling& spelling) {
    SymbolNames names = temporary_names(kernel);
    for (int i = 0; i < model.dof(); ++i) {
        names[model.joints[i].symbol] = fmt::format("q[{}]", i);
        names[model.joints[i].velocity] = fmt::format("qd[{}]", i);
    }
    for (const model::Parameter& p : model.parameters) names[p.symbol] = fmt::format(fmt::runtime(spelling.parameter), p.name);
    names[ir::precision()] = spelling.precision;
    return names;
}

Reads reads(const model::Model& model, const ir::Kernel& kernel) {
    symbolic::SymbolSet used;
    for (const ir::Step& s : kernel.steps) symbolic::collect_symbols(s.rhs, used);
    for (const ir::Output& o : kernel.outputs)
        for (const GiNaC::ex& e : o.entries) symbolic::collect_symbols(e, used);
    if (!kernel.flag.is_zero()) symbolic::collect_symbols(kernel.flag, used);
    Reads r;
    for (const model::Joint& j : model.joints) {
        r.q = r.q || used.count(j.symbol) > 0;
        r.qd = r.qd || used.count(j.velocity) > 0;
    }
    for (const model::Parameter& p : model.parameters) r.p = r.p || used.count(p.symbol) > 0;
    return r;
}

}  // namespace kingen::emit
