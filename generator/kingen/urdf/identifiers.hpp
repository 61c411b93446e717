// The kingen names of a robot description's robot, links and joints, which may be any string in URDF.
#pragma once

#include <string>

namespace kingen::urdf {

// What a name names: joints (and mimic joints) are names in expressions as well, the robot a C++ namespace.
enum class NameKind { robot, link, joint };

// A valid kingen name (model::is_valid_name) for `name`: `name` itself when it is one; otherwise every character
// outside [A-Za-z0-9_] becomes '_', runs of '_' collapse into one (a double underscore is reserved in C++), a
// result that does not start with a letter gets the prefix "urdf_" ("6dof" -> "urdf_6dof", "-Link" ->
// "urdf_Link"), and a C++ keyword, an expression builtin (joints: pi, sin, ...) or a namespace the generated
// header uses (robot: std, Eigen, ...) gets a '_' appended ("class" -> "class_", "pi" -> "pi_").
std::string identifier(const std::string& name, NameKind kind);

}  // namespace kingen::urdf
