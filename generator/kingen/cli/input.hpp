// What every subcommand reads: a kingen spec (YAML) or a robot description (URDF) with the sub-tree to take of it.
#pragma once

#include "kingen/model/model.hpp"
#include "kingen/spec/ast.hpp"
#include "kingen/urdf/read.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace kingen::cli {

struct Input {
    std::string path;
    urdf::Selection selection;  // --root, --tip: URDF only
};

// The positional SPEC argument and the --root/--tip options.
void add_input(CLI::App& command, Input& input);

// A URDF (urdf::is_urdf) through urdf::load, anything else through spec::load; --root or --tip with a YAML spec
// is an error.
spec::Spec read(const Input& input);
model::Model load(const Input& input);

// What is wrong with `name` as the --name of the chain read, or nothing (CLI11's validator form).
std::string chain_name_problem(const std::string& name);

}  // namespace kingen::cli
