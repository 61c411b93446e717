#include "kingen/derive/differentiate.hpp"

#include "kingen/symbolic/constant.hpp"
#include "kingen/symbolic/trig_call.hpp"

#include <map>

namespace kingen::derive {
namespace {

using ExMap = std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less>;

// d value = Σ over its symbols σ of ∂value/∂σ · dσ.
GiNaC::ex chain_rule(const GiNaC::ex& value, const ExMap& derivatives) {
    symbolic::SymbolSet symbols;
    symbolic::collect_symbols(value, symbols);
    GiNaC::ex sum = 0;
    for (const GiNaC::ex& s : symbols)
        if (const auto d = derivatives.find(s); d != derivatives.end())
            sum += value.diff(GiNaC::ex_to<GiNaC::symbol>(s)) * d->second;
    return sum;
}

}  // namespace

std::vector<GiNaC::ex> directional_derivative(Program& program, const std::vector<GiNaC::ex>& values,
                                              const GiNaC::exmap& seed) {
    ExMap derivatives(seed.begin(), seed.end());
    // The program keeps cos and sin of one angle as a pair: d cos x = −sin x dx reuses the sine's temporary.
    ExMap cosine, sine;  // angle -> temporary
    const std::size_t original = program.steps().size();
    for (std::size_t i = 0; i < original; ++i) {
        const ir::Step& step = program.steps()[i];
        if (symbolic::is_cos(step.rhs)) cosine[step.rhs.op(0)] = step.lhs;
        if (symbolic::is_sin(step.rhs)) sine[step.rhs.op(0)] = step.lhs;
    }
    for (std::size_t i = 0; i < original; ++i) {
        const ir::Step step = program.steps()[i];  // copied: binding below appends to the steps
        GiNaC::ex d;
        if (symbolic::is_cos(step.rhs) || symbolic::is_sin(step.rhs)) {
            const GiNaC::ex angle = step.rhs.op(0);
            const GiNaC::ex d_angle = chain_rule(angle, derivatives);
            if (d_angle.is_zero()) continue;
            const bool cos = symbolic::is_cos(step.rhs);
            const auto partner = (cos ? sine : cosine).find(angle);
            const GiNaC::ex other = partner != (cos ? sine : cosine).end() ? partner->second
                                                                          : GiNaC::ex(cos ? GiNaC::sin(angle) : GiNaC::cos(angle));
            d = cos ? -other * d_angle : other * d_angle;
        } else {
            d = chain_rule(step.rhs, derivatives);
        }
        if (!d.is_zero()) derivatives[step.lhs] = program.bind(d);
    }
    std::vector<GiNaC::ex> out;
    for (const GiNaC::ex& v : values) out.push_back(program.bind(chain_rule(v, derivatives)));
    return out;
}

}  // namespace kingen::derive
