// Reads a spec file (YAML) into the spec AST, checking its structure: keys, types, required fields.
#pragma once

#include "kingen/spec/ast.hpp"

#include <string>

namespace kingen::spec {

// Throws kingen::Error naming file, line and column for anything malformed.
Spec load(const std::string& path);
// The same for text already in memory; `file` names it in diagnostics.
Spec parse(const std::string& text, const std::string& file);

}  // namespace kingen::spec
