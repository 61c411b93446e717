// Reads a robot description (URDF) into the spec AST, the same a kingen spec file gives.
//
// The mapping (the reference for README's URDF section):
// - The spec is named after the robot (mapped to an identifier, see below); its source is the file's basename,
//   its description "<robot name>, imported from <basename>".
// - joints: every revolute, continuous and prismatic joint of the selection that is not a mimic, in the URDF's
//   order (the one ROS lists joints in). Continuous joints are revolute without limits; revolute and prismatic
//   joints take lower and upper from <limit>, and every joint with a <limit> its velocity; lower = upper and
//   velocity 0 are read as not given (no limits, no velocity limit).
// - mimic: each mimic joint of the selection, following its master (an independent joint of the selection)
//   with <mimic>'s multiplier and offset where written; the model substitutes multiplier * master + offset.
// - frames: one per link, named after it, parents before children (depth first from the root, children in the
//   order of their joints). The root link's frame sits on world; a root link named "world" is kingen's world
//   frame itself. Every other frame's transform is its joint's origin, "T(x, y, z) RPY(r, p, y)" (each left
//   out when zero), followed by the joint's motion about or along its axis (missing: x): Rx(q), Rz(-q), ...
//   for a coordinate axis, Rot(ax, ay, az, q) otherwise; Tx(q), ... or Tu(ax, ay, az, q) for prismatic joints;
//   a mimic joint moves by its own name. Fixed joints give the origin alone. Each frame's comment names its
//   joint: "joint <URDF name> (<URDF type>)".
// - Numbers: the shortest decimal that reads back as the file's value; angles (rpy, revolute limits and
//   revolute mimic offsets) within 1e-9 rad of a multiple of pi/12 become that multiple (exact_angle.hpp).
// - Names: links, joints and the robot whose names are not kingen names get identifiers (identifiers.hpp), and
//   keep their URDF name in urdf_name; two names mapping to one identifier are an error.
// - Selection: a root link (default: the URDF's root) and tip links below it; the links on the paths from the
//   root to the tips (without tips, the root's whole subtree) and the joints between them.
// - Refused, at the offending element: malformed XML, anything urdfdom rejects, a joint naming an unknown link,
//   a link with two parents, a cycle, two roots, floating and planar joints, a zero axis, a mimic of an
//   unknown joint or of one that is fixed, a mimic itself or outside the selection, colliding names.
#pragma once

#include "kingen/spec/ast.hpp"

#include <string>
#include <vector>

namespace kingen::urdf {

// Link names; an empty root is the URDF's root, no tips the root's whole subtree.
struct Selection {
    std::string root;
    std::vector<std::string> tips;
};

// Throws kingen::Error at file:line:column for a bad robot description, and without a location for a
// selection naming a link that is not there.
spec::Spec load(const std::string& path, const Selection& selection = {});
// The same for text already in memory; `file` names it in diagnostics.
spec::Spec parse(const std::string& text, const std::string& file, const Selection& selection = {});

// A robot description rather than a kingen spec: named *.urdf or *.xml (any case), or its first non-blank
// character is '<'.
bool is_urdf(const std::string& path);

}  // namespace kingen::urdf
