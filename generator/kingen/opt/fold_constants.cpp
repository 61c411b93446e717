#include "kingen/opt/fold_constants.hpp"

#include "kingen/derive/constant.hpp"
#include "kingen/derive/program.hpp"
#include "kingen/derive/select.hpp"

namespace kingen::opt {
namespace {

struct FoldSelect : GiNaC::map_function {
    GiNaC::ex operator()(const GiNaC::ex& e) override {
        const GiNaC::ex m = e.map(*this);
        if (!is_ex_the_function(m, derive::select)) return m;
        if (m.op(1).is_equal(m.op(2))) return m.op(1);
        const GiNaC::ex& c = m.op(0);
        if (GiNaC::is_a<GiNaC::relational>(c) && derive::is_constant(c.op(0) - c.op(1)) &&
            GiNaC::is_a<GiNaC::numeric>((c.op(0) - c.op(1)).evalf()))
            return static_cast<bool>(GiNaC::ex_to<GiNaC::relational>(c)) ? m.op(1) : m.op(2);
        return m;
    }
};

}  // namespace

derive::Kernel fold_constants(derive::Kernel k) {
    FoldSelect fold;
    GiNaC::exmap known;  // temporary -> operand it turned out to be
    std::vector<derive::Step> kept;
    for (derive::Step& s : k.steps) {
        if (!known.empty()) s.rhs = s.rhs.subs(known);
        s.rhs = fold(s.rhs);
        if (derive::is_operand(s.rhs)) known[s.lhs] = s.rhs;
        else kept.push_back(s);
    }
    if (known.empty()) return k;
    k.steps = kept;
    for (derive::Output& o : k.outputs)
        for (GiNaC::ex& e : o.entries) e = e.subs(known);
    if (!k.flag.is_zero()) k.flag = k.flag.subs(known);
    return k;
}

}  // namespace kingen::opt
