#include "kingen/derive/trig.hpp"

#include "kingen/symbolic/is_a.hpp"

namespace kingen::derive {

SplitAngle split_angle(const GiNaC::ex& angle, const model::JointSymbols& joints) {
    SplitAngle out;
    const GiNaC::ex e = angle.expand();
    const std::vector<int> present = joints.in(e);  // the others have coefficient 0
    GiNaC::exmap at_zero;
    for (const int q : present) at_zero[joints.symbol(q)] = 0;
    const GiNaC::ex constant = e.subs(at_zero);
    // Only exact multiples of pi/2 come out: other constants stay inside the argument.
    const GiNaC::ex quarters = (constant / (GiNaC::Pi / 2)).expand();
    out.base = e;
    if (symbolic::is_a<GiNaC::numeric>(quarters) && GiNaC::ex_to<GiNaC::numeric>(quarters).is_integer()) {
        const long k = GiNaC::ex_to<GiNaC::numeric>(quarters).to_long();
        out.quarter = static_cast<int>(((k % 4) + 4) % 4);
        out.base = (e - constant).expand();
    }
    for (const int q : present) {
        const GiNaC::ex k = out.base.coeff(joints.symbol(q), 1);
        if (k.is_zero()) continue;
        if (symbolic::is_a<GiNaC::numeric>(k) && GiNaC::ex_to<GiNaC::numeric>(k).is_negative()) {
            out.sign = -1;
            out.base = (-out.base).expand();
        }
        break;
    }
    return out;
}

SplitAngle split_angle(const GiNaC::ex& angle, const std::vector<GiNaC::symbol>& joints) {
    return split_angle(angle, model::JointSymbols(joints));
}

std::pair<GiNaC::ex, GiNaC::ex> rotate(const SplitAngle& split, const GiNaC::ex& cos_base, const GiNaC::ex& sin_base) {
    const GiNaC::ex c = cos_base, s = split.sign * sin_base;
    switch (split.quarter) {
        case 1: return {-s, c};
        case 2: return {-c, -s};
        case 3: return {s, -c};
        default: return {c, s};
    }
}

std::pair<GiNaC::ex, GiNaC::ex> cos_sin(const GiNaC::ex& angle, const std::vector<GiNaC::symbol>& joints) {
    const SplitAngle split = split_angle(angle, joints);
    return rotate(split, GiNaC::cos(split.base), GiNaC::sin(split.base));
}

}  // namespace kingen::derive
