#include "kingen/opt/hoist_trig.hpp"

#include "kingen/symbolic/constant.hpp"
#include "kingen/symbolic/trig_call.hpp"

namespace kingen::opt {

ir::Kernel hoist_trig(ir::Kernel kernel) {
    const std::vector<ir::Step>& steps = kernel.steps;
    // Forwards: which steps are, or depend on, a sin/cos; the independent sin/cos steps are hoisted.
    symbolic::SerialSet trig_dependent;
    std::vector<bool> hoisted(steps.size(), false);
    for (std::size_t i = 0; i < steps.size(); ++i) {
        bool dependent = false;
        symbolic::for_each_symbol(steps[i].rhs, [&](const GiNaC::symbol& u) { dependent = dependent || symbolic::contains(trig_dependent, u); });
        if (symbolic::is_trig(steps[i].rhs) && !dependent) hoisted[i] = true;
        if (dependent || symbolic::is_trig(steps[i].rhs)) trig_dependent.insert(symbolic::serial(steps[i].lhs));
    }
    // Backwards: what the hoisted angles need (none of it depends on a sin/cos).
    symbolic::SerialSet needed;
    std::vector<bool> before(steps.size(), false);
    for (std::size_t i = steps.size(); i-- > 0;) {
        if (hoisted[i]) symbolic::collect_serials(steps[i].rhs, needed);
        else if (symbolic::contains(needed, steps[i].lhs)) {
            before[i] = true;
            symbolic::collect_serials(steps[i].rhs, needed);
        }
    }
    std::vector<ir::Step> ordered;
    for (std::size_t i = 0; i < steps.size(); ++i)
        if (before[i]) ordered.push_back(steps[i]);
    for (std::size_t i = 0; i < steps.size(); ++i)
        if (hoisted[i]) ordered.push_back(steps[i]);
    for (std::size_t i = 0; i < steps.size(); ++i)
        if (!before[i] && !hoisted[i]) ordered.push_back(steps[i]);
    kernel.steps = std::move(ordered);
    return kernel;
}

}  // namespace kingen::opt
