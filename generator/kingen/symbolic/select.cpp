#include "kingen/symbolic/select.hpp"

#include "kingen/symbolic/is_a.hpp"

namespace kingen::symbolic {
namespace {

// Decided as soon as the condition is: both sides numbers.
GiNaC::ex select_eval(const GiNaC::ex& condition, const GiNaC::ex& a, const GiNaC::ex& b) {
    if (GiNaC::is_a<GiNaC::relational>(condition) && symbolic::is_a<GiNaC::numeric>(condition.lhs()) &&
        symbolic::is_a<GiNaC::numeric>(condition.rhs()))
        return static_cast<bool>(GiNaC::ex_to<GiNaC::relational>(condition)) ? a : b;
    return select(condition, a, b).hold();
}

GiNaC::ex select_evalf(const GiNaC::ex& condition, const GiNaC::ex& a, const GiNaC::ex& b) {
    return select_eval(condition.evalf(), a.evalf(), b.evalf());
}

// Every C-like context (kingen's C++ one included) writes a conditional expression.
void select_print_c(const GiNaC::ex& condition, const GiNaC::ex& a, const GiNaC::ex& b, const GiNaC::print_context& c) {
    c.s << '(';
    condition.print(c, 0);
    c.s << " ? ";
    a.print(c, 0);
    c.s << " : ";
    b.print(c, 0);
    c.s << ')';
}

}  // namespace

REGISTER_FUNCTION(select, eval_func(select_eval).evalf_func(select_evalf).print_func<GiNaC::print_csrc>(select_print_c))

}  // namespace kingen::symbolic
