#include "kingen/opt/dead_code.hpp"

#include "kingen/symbolic/constant.hpp"

namespace kingen::opt {

using symbolic::collect_symbols;
using symbolic::SymbolSet;

ir::Kernel remove_dead_code(ir::Kernel kernel) {
    SymbolSet live;
    for (const ir::Output& o : kernel.outputs)
        for (const GiNaC::ex& e : o.entries) collect_symbols(e, live);
    std::vector<ir::Step> kept;
    for (auto it = kernel.steps.rbegin(); it != kernel.steps.rend(); ++it) {
        if (!live.count(it->lhs)) continue;
        collect_symbols(it->rhs, live);
        kept.push_back(*it);
    }
    kernel.steps.assign(kept.rbegin(), kept.rend());
    return kernel;
}

}  // namespace kingen::opt
