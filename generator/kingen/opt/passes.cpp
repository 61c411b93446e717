#include "kingen/opt/passes.hpp"

#include "kingen/opt/cse.hpp"
#include "kingen/opt/dead_code.hpp"
#include "kingen/opt/fold_constants.hpp"
#include "kingen/opt/hoist_trig.hpp"
#include "kingen/opt/share_factors.hpp"

namespace kingen::opt {

ir::Kernel optimise(ir::Kernel kernel) {
    kernel = fold_constants(std::move(kernel));
    kernel = remove_dead_code(std::move(kernel));  // first too: CSE then sees only live steps
    kernel = eliminate_common_subexpressions(std::move(kernel));
    kernel = fold_constants(std::move(kernel));
    kernel = share_factors(remove_dead_code(std::move(kernel)));  // single uses counted on live steps only
    return hoist_trig(remove_dead_code(std::move(kernel)));
}

}  // namespace kingen::opt
