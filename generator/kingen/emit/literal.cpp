#include "kingen/emit/literal.hpp"

#include "kingen/emit/print_contexts.hpp"

namespace kingen::emit {

std::string double_literal(const GiNaC::ex& value) {
    return double_literal(GiNaC::ex_to<GiNaC::numeric>(value.evalf()).to_double());
}

}  // namespace kingen::emit
