#include "kingen/emit/literal.hpp"

#include "kingen/emit/print_contexts.hpp"

#include <fmt/format.h>

namespace kingen::emit {

std::string double_literal(const GiNaC::ex& value) {
    return double_literal(GiNaC::ex_to<GiNaC::numeric>(value.evalf()).to_double());
}

std::string string_literal(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\' || c == '?') out += {'\\', c};  // '?': no C trigraph (two of them and a third character)
        else if (byte >= 0x20 && byte < 0x7f) out += c;
        else out += fmt::format("\\{:03o}", byte);
    }
    return out + "\"";
}

}  // namespace kingen::emit
