#include "kingen/emit/literal.hpp"

#include "kingen/emit/print_contexts.hpp"

namespace kingen::emit {

std::string double_literal(const GiNaC::ex& value) {
    std::string s = shortest(GiNaC::ex_to<GiNaC::numeric>(value.evalf()).to_double());
    if (s.find_first_of(".eni") == std::string::npos) s += ".0";
    return s;
}

}  // namespace kingen::emit
