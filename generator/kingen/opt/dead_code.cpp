#include "kingen/opt/dead_code.hpp"

#include <set>

namespace kingen::opt {
namespace {

using SymbolSet = std::set<GiNaC::ex, GiNaC::ex_is_less>;

void collect_symbols(const GiNaC::ex& e, SymbolSet& out) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) out.insert(e);
    for (std::size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out);
}

}  // namespace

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
