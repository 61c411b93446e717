#include "kingen/cli/commands.hpp"

#include "kingen/model/build.hpp"

#include <fmt/format.h>

#include <ostream>

namespace kingen::cli {

int check(const std::string& spec, std::ostream& out) {
    const model::Model m = model::load(spec);
    int leaves = 0;
    for (int f = 1; f < static_cast<int>(m.frames.size()); ++f) leaves += m.is_leaf(f);
    out << fmt::format("{}: ok\n", spec);
    out << fmt::format("chain '{}'{}\n", m.name, m.description.empty() ? "" : ": " + m.description);
    std::string joints;
    for (const model::Joint& j : m.joints)
        joints += fmt::format("{}{} ({})", joints.empty() ? "" : ", ", j.name,
                              j.type == model::Joint::Type::revolute ? "revolute" : "prismatic");
    out << fmt::format("dof: {}{}\n", m.dof(), joints.empty() ? "" : " — " + joints);
    out << fmt::format("frames: {} besides world ({} leaf)\n", m.frames.size() - 1, leaves);
    out << fmt::format("points: {}\n", m.points.size());
    out << fmt::format("parameters: {}\n", m.parameters.size());
    return 0;
}

}  // namespace kingen::cli
