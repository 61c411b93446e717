// Maps a robot description's names to kingen names.
#include "kingen/urdf/identifiers.hpp"

#include "kingen/model/expression.hpp"
#include "kingen/model/names.hpp"

#include <cctype>

namespace kingen::urdf {
namespace {

bool is_word_character(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// A name the mapped text may not be although it is an identifier.
bool is_taken(const std::string& name, NameKind kind) {
    if (model::is_cpp_keyword(name)) return true;
    if (kind == NameKind::joint) return model::is_expression_builtin(name);
    if (kind == NameKind::robot) return model::is_reserved_namespace(name);
    return false;
}

}  // namespace

std::string identifier(const std::string& name, NameKind kind) {
    if (model::is_valid_name(name) && !is_taken(name, kind)) return name;
    std::string mapped;
    for (char c : name) {
        const char out = is_word_character(c) ? c : '_';
        if (!(out == '_' && !mapped.empty() && mapped.back() == '_')) mapped += out;
    }
    if (mapped.empty() || !std::isalpha(static_cast<unsigned char>(mapped[0])))
        mapped = (mapped.empty() || mapped[0] != '_' ? "urdf_" : "urdf") + mapped;
    if (is_taken(mapped, kind)) mapped += '_';
    return mapped;
}

}  // namespace kingen::urdf
