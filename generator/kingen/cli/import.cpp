// `kingen import`: writes the kingen spec equivalent to a robot description (URDF), to read, edit and keep.
#include "kingen/cli/commands.hpp"

#include "kingen/emit/write_files.hpp"
#include "kingen/error.hpp"
#include "kingen/model/build.hpp"
#include "kingen/spec/to_yaml.hpp"
#include "kingen/version.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

namespace kingen::cli {
namespace {

struct ImportOptions {
    Input input;
    std::string output;  // the spec file to write; standard output without
    std::string name;    // the chain's name instead of the robot's
};

int import(const ImportOptions& o, std::ostream& out) {
    if (!urdf::is_urdf(o.input.path)) throw Error(o.input.path + " is not a URDF file (kingen import reads robot descriptions)");
    spec::Spec s = read(o.input);
    if (!o.name.empty()) s.name.value = o.name;
    model::build(s);  // what cannot be generated is not written either
    const std::string file = std::filesystem::path(o.input.path).filename().string();
    const std::string yaml = spec::to_yaml(s, fmt::format("Imported by kingen {} from {}: 'kingen generate' on this file "
                                                          "writes the same header as on {}.", version, file, file));
    if (o.output.empty()) {
        out << yaml;
        return 0;
    }
    emit::write_files({{o.output, yaml}});
    out << "wrote " << o.output << " (" << s.joints.size() << " joints, " << s.frames.size() << " frames)\n";
    return 0;
}

}  // namespace

void add_import(CLI::App& app, int& exit_code) {
    const auto o = std::make_shared<ImportOptions>();
    CLI::App* command = app.add_subcommand("import", "write the kingen spec (YAML) of a robot description (URDF)");
    add_input(*command, o->input);
    command->add_option("-o,--output", o->output, "the spec file to write (default: standard output)");
    command->add_option("--name", o->name, "name the chain NAME instead of after the robot")
        ->check(chain_name_problem);
    command->callback([o, &exit_code] { exit_code = import(*o, std::cout); });
}

}  // namespace kingen::cli
