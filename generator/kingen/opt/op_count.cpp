#include "kingen/opt/op_count.hpp"

#include "kingen/symbolic/is_a.hpp"
#include "kingen/symbolic/select.hpp"
#include "kingen/symbolic/trig_call.hpp"

#include <fmt/format.h>

#include <map>
#include <vector>

namespace kingen::opt {
namespace {

void count(const GiNaC::ex& e, OpCount& n);

void count_operands(const GiNaC::ex& e, OpCount& n) {
    for (std::size_t i = 0; i < e.nops(); ++i) count(e.op(i), n);
}

void count_sum(const GiNaC::ex& e, OpCount& n) {
    n.add += static_cast<int>(e.nops()) - 1;
    count_operands(e, n);
}

// A factor x^k with a negative number k.
bool is_divisor(const GiNaC::ex& f) {
    return symbolic::is_a<GiNaC::power>(f) && symbolic::is_a<GiNaC::numeric>(f.op(1)) &&
           GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative();
}

void count_product(const GiNaC::ex& e, OpCount& n) {
    int factors = 0, divisors = 0;
    for (std::size_t i = 0; i < e.nops(); ++i) {
        const GiNaC::ex& f = e.op(i);
        if (f.is_equal(-1)) continue;  // a negation
        if (is_divisor(f)) {
            ++divisors;
            count(GiNaC::pow(f.op(0), -f.op(1)), n);  // the divisor's own work
        } else {
            ++factors;
            count(f, n);
        }
    }
    if (factors == 0) factors = 1;  // 1/x: the division alone
    n.mul += factors - 1;
    n.div += divisors;
    // Several divisors: a/(x*y) is computed as a/x/y here, one division each.
}

// x^k for a number k, beyond the work of x.
void count_numeric_power(GiNaC::numeric k, OpCount& n) {
    if (k.is_negative()) {
        ++n.div;
        k = -k;
    }
    if (k.denom() == 2) {
        ++n.sqrt;
        k = (k - GiNaC::numeric(1, 2));  // x^(m + 1/2) = x^m · sqrt(x)
        if (!k.is_zero()) ++n.mul;
    }
    if (k.is_integer() && k.to_int() > 1) n.mul += k.to_int() - 1;
}

void count_power(const GiNaC::ex& e, OpCount& n) {
    count(e.op(0), n);
    if (!symbolic::is_a<GiNaC::numeric>(e.op(1))) {  // a symbolic exponent: pow(), counted as a call
        ++n.mul;
        count(e.op(1), n);
        return;
    }
    count_numeric_power(GiNaC::ex_to<GiNaC::numeric>(e.op(1)), n);
}

void count_call(const GiNaC::ex& e, OpCount& n) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    if (name == "sin") ++n.sin;
    else if (name == "cos") ++n.cos;
    else if (name == "atan2") ++n.atan2;
    else if (name == "select") ++n.select;
    count_operands(e, n);
}

// Operations of one expression tree; symbols and numbers are free, and so are relations (both sides
// counted) and any other container.
void count(const GiNaC::ex& e, OpCount& n) {
    if (GiNaC::is_a<GiNaC::symbol>(e) || symbolic::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e)) return;
    if (symbolic::is_a<GiNaC::add>(e)) return count_sum(e, n);
    if (symbolic::is_a<GiNaC::mul>(e)) return count_product(e, n);
    if (symbolic::is_a<GiNaC::power>(e)) return count_power(e, n);
    if (GiNaC::is_a<GiNaC::function>(e)) return count_call(e, n);
    count_operands(e, n);
}

}  // namespace

OpCount count_ops(const ir::Kernel& k) {
    OpCount n;
    n.temporaries = static_cast<int>(k.steps.size());
    // cos(a) and sin(a) anywhere in the program are one sincos, and their argument is computed once.
    std::vector<bool> paired(k.steps.size(), false);
    std::map<GiNaC::ex, std::vector<std::size_t>, GiNaC::ex_is_less> sines;  // angle -> its sin steps, lookup only
    for (std::size_t j = k.steps.size(); j-- > 0;)
        if (symbolic::is_sin(k.steps[j].rhs)) sines[k.steps[j].rhs.op(0)].push_back(j);  // the first one last
    for (std::size_t i = 0; i < k.steps.size(); ++i) {
        if (!symbolic::is_cos(k.steps[i].rhs)) continue;
        const auto sine = sines.find(k.steps[i].rhs.op(0));
        if (sine == sines.end() || sine->second.empty()) continue;
        paired[i] = paired[sine->second.back()] = true;
        sine->second.pop_back();
        ++n.sincos;
        count(k.steps[i].rhs.op(0), n);
    }
    for (std::size_t i = 0; i < k.steps.size(); ++i)
        if (!paired[i]) count(k.steps[i].rhs, n);
    if (!k.flag.is_zero()) count(k.flag, n);
    for (const ir::Output& o : k.outputs)
        for (const GiNaC::ex& e : o.entries) count(e, n);  // operands: free, unless a pass left more
    return n;
}

std::string ops_summary(const OpCount& n) {
    std::string s = fmt::format("ops: {} mul, {} add, {} div, {} sincos", n.mul, n.add, n.div, n.sincos);
    if (n.sin) s += fmt::format(", {} sin", n.sin);
    if (n.cos) s += fmt::format(", {} cos", n.cos);
    if (n.sqrt) s += fmt::format(", {} sqrt", n.sqrt);
    if (n.atan2) s += fmt::format(", {} atan2", n.atan2);
    if (n.select) s += fmt::format(", {} select", n.select);
    return s + fmt::format(", {} temporaries", n.temporaries);
}

std::string ops_summary(const ir::Kernel& k) {
    return ops_summary(count_ops(k)) + (k.base ? ", besides " + k.base->name() + "'s" : "");
}

}  // namespace kingen::opt
