#include "kingen/cli/input.hpp"

#include "kingen/error.hpp"
#include "kingen/model/build.hpp"
#include "kingen/model/names.hpp"
#include "kingen/spec/load.hpp"

namespace kingen::cli {

void add_input(CLI::App& command, Input& input) {
    command.add_option("spec", input.path, "the chain: a kingen spec (YAML) or a robot description (URDF)")->required();
    command.add_option("--root", input.selection.root, "URDF: the link to start from (default: the URDF's root)");
    command.add_option("--tip", input.selection.tips,
                       "URDF: keep only the links from the root to this one (repeatable; default: every link)");
}

spec::Spec read(const Input& input) {
    if (urdf::is_urdf(input.path)) return urdf::load(input.path, input.selection);
    if (!input.selection.root.empty() || !input.selection.tips.empty())
        throw Error("--root and --tip select links of a URDF; " + input.path + " is a kingen spec");
    return spec::load(input.path);
}

model::Model load(const Input& input) { return model::build(read(input)); }

std::string chain_name_problem(const std::string& s) {
    if (!model::is_valid_name(s)) return "'" + s + "' is not a valid C++ identifier";
    return model::is_reserved_namespace(s) ? "'" + s + "' is a namespace the generated C++ header uses" : std::string();
}

}  // namespace kingen::cli
