#include "kingen/derive/program.hpp"

#include "kingen/symbolic/constant.hpp"
#include "kingen/symbolic/stable_order.hpp"
#include "kingen/symbolic/temporary.hpp"
#include "kingen/derive/trig.hpp"

namespace kingen::derive {

bool Program::Less::operator()(const GiNaC::ex& a, const GiNaC::ex& b) const {
    const unsigned ha = a.gethash(), hb = b.gethash();
    return ha != hb ? ha < hb : symbolic::stable_compare(a, b) < 0;
}

GiNaC::symbol Program::fresh(const std::string& prefix) {
    return symbolic::make_temporary(prefix + std::to_string(count_++));
}

GiNaC::ex Program::bind(const GiNaC::ex& value) {
    const GiNaC::ex v = value.expand();
    if (ir::is_operand(v)) return v;
    if (const auto known = values_.find(v); known != values_.end()) return known->second;
    if (const auto negated = values_.find((-v).expand()); negated != values_.end()) return -negated->second;
    const GiNaC::symbol t = fresh("t");
    steps_.push_back({t, v});
    values_.emplace(v, t);
    return t;
}

std::pair<GiNaC::ex, GiNaC::ex> Program::cos_sin(const GiNaC::ex& angle) {
    const SplitAngle split = split_angle(angle, joints_);
    if (symbolic::is_constant(split.base)) return rotate(split, GiNaC::cos(split.base), GiNaC::sin(split.base));
    auto known = trig_.find(split.base);
    if (known == trig_.end()) {
        const int index = count_++;
        const GiNaC::symbol c = symbolic::make_temporary("c" + std::to_string(index));
        const GiNaC::symbol s = symbolic::make_temporary("s" + std::to_string(index));
        steps_.push_back({c, GiNaC::cos(split.base)});
        steps_.push_back({s, GiNaC::sin(split.base)});
        known = trig_.emplace(split.base, std::make_pair(GiNaC::ex(c), GiNaC::ex(s))).first;
    }
    return rotate(split, known->second.first, known->second.second);
}

}  // namespace kingen::derive
