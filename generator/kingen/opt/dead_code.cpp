#include "kingen/opt/dead_code.hpp"

#include "kingen/symbolic/constant.hpp"

namespace kingen::opt {

using symbolic::collect_serials;

ir::Kernel remove_dead_code(ir::Kernel kernel) {
    symbolic::SerialSet live;
    for (const ir::Output& o : kernel.outputs)
        for (const GiNaC::ex& e : o.entries) collect_serials(e, live);
    std::vector<ir::Step> kept;
    for (auto it = kernel.steps.rbegin(); it != kernel.steps.rend(); ++it) {
        if (!symbolic::contains(live, it->lhs)) continue;
        collect_serials(it->rhs, live);
        kept.push_back(*it);
    }
    kernel.steps.assign(kept.rbegin(), kept.rend());
    return kernel;
}

}  // namespace kingen::opt
