// Builds the model IR from a spec AST: resolves names, expands DH tables, parses and checks every expression.
#pragma once

#include "kingen/model/model.hpp"
#include "kingen/spec/ast.hpp"

namespace kingen::model {

// Throws kingen::Error (file:line:column) for any semantic problem in the spec.
Model build(const spec::Spec& spec);

// spec::load followed by build.
Model load(const std::string& path);

}  // namespace kingen::model
