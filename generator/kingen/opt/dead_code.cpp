#include "kingen/opt/dead_code.hpp"

#include "kingen/derive/constant.hpp"

namespace kingen::opt {

using derive::collect_symbols;
using derive::SymbolSet;

derive::Kernel remove_dead_code(derive::Kernel kernel) {
    SymbolSet live;
    for (const derive::Output& o : kernel.outputs)
        for (const GiNaC::ex& e : o.entries) collect_symbols(e, live);
    std::vector<derive::Step> kept;
    for (auto it = kernel.steps.rbegin(); it != kernel.steps.rend(); ++it) {
        if (!live.count(it->lhs)) continue;
        collect_symbols(it->rhs, live);
        kept.push_back(*it);
    }
    kernel.steps.assign(kept.rbegin(), kept.rend());
    return kernel;
}

}  // namespace kingen::opt
