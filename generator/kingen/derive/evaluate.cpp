#include "kingen/derive/evaluate.hpp"

#include "kingen/symbolic/is_a.hpp"

#include <cmath>

namespace kingen::derive {

std::vector<double> evaluate(const ir::Kernel& kernel, const GiNaC::exmap& inputs) {
    GiNaC::exmap values = inputs;
    values[ir::precision()] = 1e-12;
    for (const ir::Step& s : kernel.steps) values[s.lhs] = s.rhs.subs(values).evalf();
    std::vector<double> out;
    for (const ir::Output& o : kernel.outputs)
        for (const GiNaC::ex& e : o.entries) {
            const GiNaC::ex v = e.subs(values).evalf();
            out.push_back(symbolic::is_a<GiNaC::numeric>(v) ? GiNaC::ex_to<GiNaC::numeric>(v).to_double() : std::nan(""));
        }
    return out;
}

}  // namespace kingen::derive
