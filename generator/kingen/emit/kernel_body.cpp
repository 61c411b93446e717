#include "kingen/emit/kernel_body.hpp"

#include "kingen/emit/wrap_lines.hpp"
#include "kingen/symbolic/constant.hpp"
#include "kingen/symbolic/trig_call.hpp"

#include <algorithm>

namespace kingen::emit {

std::string declarations(std::vector<ir::Step>::const_iterator first, std::vector<ir::Step>::const_iterator last,
                         const Language& language) {
    std::string out;
    for (auto s = first; s != last; ++s) out += wrap_lines(language.declare(language.name(s->lhs), language.print(s->rhs)));
    return out;
}

TrigRun leading_trig_run(const std::vector<ir::Step>& steps) {
    const auto first = std::find_if(steps.begin(), steps.end(), [](const ir::Step& s) { return symbolic::is_trig(s.rhs); });
    symbolic::SymbolSet run;
    auto last = first;
    for (; last != steps.end() && symbolic::is_trig(last->rhs); ++last) {
        symbolic::SymbolSet uses;
        symbolic::collect_symbols(last->rhs, uses);
        if (std::any_of(uses.begin(), uses.end(), [&](const GiNaC::ex& u) { return run.count(u) > 0; })) break;
        run.insert(last->lhs);
    }
    return {first, last};
}

}  // namespace kingen::emit
