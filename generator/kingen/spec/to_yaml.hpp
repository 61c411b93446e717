// Writes a spec AST as a kingen spec file (YAML), the inverse of spec::parse: what `kingen import` writes.
#pragma once

#include "kingen/spec/ast.hpp"

#include <string>

namespace kingen::spec {

// Every field that spec::parse reads, in the order README documents them; frames carry their `comment`.
// `heading` (may be empty) becomes the comment lines at the top. parse(to_yaml(s)) builds the same model as s.
std::string to_yaml(const Spec& spec, const std::string& heading);

}  // namespace kingen::spec
