#include "kingen/ir/step.hpp"

#include "kingen/symbolic/constant.hpp"
#include "kingen/symbolic/is_a.hpp"

namespace kingen::ir {

bool is_operand(const GiNaC::ex& v) {
    if (GiNaC::is_a<GiNaC::symbol>(v)) return true;
    if (symbolic::is_a<GiNaC::mul>(v) && v.nops() == 2 && v.op(1).is_equal(-1)) return GiNaC::is_a<GiNaC::symbol>(v.op(0));
    if (symbolic::is_a<GiNaC::mul>(v) && v.nops() == 2 && v.op(0).is_equal(-1)) return GiNaC::is_a<GiNaC::symbol>(v.op(1));
    return symbolic::is_constant(v);
}

}  // namespace kingen::ir
