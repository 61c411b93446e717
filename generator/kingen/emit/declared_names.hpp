// The names a generated header declares at namespace (C: file) scope, each with where it comes from, and the
// check that none is declared twice: a frame or point whose name makes its kernel's name equal another
// declaration's (a frame `kernels`: pose_kernels, also a table) is an error at that frame or point.
#pragma once

#include "kingen/error.hpp"
#include "kingen/ir/kernel.hpp"
#include "kingen/model/model.hpp"

#include <optional>
#include <string>
#include <vector>

namespace kingen::emit {

enum class HeaderLanguage { cpp, cpp_simd, c };

// The frame or point whose name a declared name carries.
struct NameOrigin {
    std::string what;  // "frame" or "point"
    std::string name;
    Location where;
};

struct DeclaredName {
    std::string name;                 // as declared: pose_tool0, ur5_pose_kernels, UR5_POSE_KERNEL_COUNT
    std::string meaning;              // "the pose kernel of frame 'tool0'", "a table of the generated header"
    std::optional<NameOrigin> from;   // none: the header itself (its tables, the loop kernels)
};

// The kernels with their _batch functions (C++ --simd) and the tables' names and types, in the header's order.
// The header's other declarations (dof, Params, ur5_params, joint_map, ...) are not listed: none starts with a
// kind's name (pose_, jacobian_, ..., orientation_, constraint), so no kernel can take one.
std::vector<DeclaredName> declared_names(const model::Model& model, const std::vector<ir::Kernel>& kernels,
                                         HeaderLanguage language);

// Throws Error(Diagnostic::name_collision) at the frame or point whose name makes a name declared twice; of two
// frames or points, at the one with the longer name (the other's name plus a suffix), else the later one.
void check_declared_names(const model::Model& model, const std::vector<ir::Kernel>& kernels, HeaderLanguage language);

}  // namespace kingen::emit
