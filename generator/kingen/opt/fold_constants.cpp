#include "kingen/opt/fold_constants.hpp"

#include "kingen/symbolic/constant.hpp"
#include "kingen/symbolic/is_a.hpp"
#include "kingen/symbolic/select.hpp"

namespace kingen::opt {
namespace {

struct FoldSelect : GiNaC::map_function {
    GiNaC::ex operator()(const GiNaC::ex& e) override {
        const GiNaC::ex m = e.map(*this);
        if (!is_ex_the_function(m, symbolic::select)) return m;
        if (m.op(1).is_equal(m.op(2))) return m.op(1);
        const GiNaC::ex& c = m.op(0);
        if (GiNaC::is_a<GiNaC::relational>(c) && symbolic::is_constant(c.op(0) - c.op(1)) &&
            symbolic::is_a<GiNaC::numeric>((c.op(0) - c.op(1)).evalf()))
            return static_cast<bool>(GiNaC::ex_to<GiNaC::relational>(c)) ? m.op(1) : m.op(2);
        return m;
    }
};

}  // namespace

ir::Kernel fold_constants(ir::Kernel k) {
    FoldSelect fold;
    GiNaC::exmap known;  // temporary -> operand it turned out to be
    std::vector<ir::Step> kept;
    for (ir::Step& s : k.steps) {
        if (!known.empty()) s.rhs = s.rhs.subs(known);
        s.rhs = fold(s.rhs);
        if (ir::is_operand(s.rhs)) known[s.lhs] = s.rhs;
        else kept.push_back(s);
    }
    if (known.empty()) return k;
    k.steps = kept;
    for (ir::Output& o : k.outputs)
        for (GiNaC::ex& e : o.entries) e = e.subs(known);
    if (!k.flag.is_zero()) k.flag = k.flag.subs(known);
    return k;
}

}  // namespace kingen::opt
