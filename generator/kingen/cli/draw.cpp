// `kingen draw`: an SVG drawing of the chain at given configurations, or its workspace map, computed with the runtime.
#include "kingen/cli/commands.hpp"

#include "kingen/cli/joint_values.hpp"
#include "kingen/draw/chain_drawing.hpp"
#include "kingen/draw/svg_writer.hpp"
#include "kingen/draw/workspace.hpp"
#include "kingen/emit/write_files.hpp"
#include "kingen/model/to_runtime.hpp"

#include <iostream>
#include <memory>

namespace kingen::cli {
namespace {

struct DrawOptions {
    Input input;
    std::vector<std::string> configurations;  // --q, each "v1,v2,..."; none: q = 0
    std::string view = "iso";
    std::string output;
    bool workspace = false;
    int samples = draw::default_samples;
    std::string tool;  // the workspace's frame or point; default: the first leaf frame
};

draw::Canvas workspace(const DrawOptions& o, const model::Model& m, const rt::Model& runtime, draw::View view) {
    if (!o.configurations.empty()) throw Error("--workspace samples configurations itself; it takes no --q");
    if (o.samples < 1) throw Error("--samples must be at least 1");
    const std::vector<int> leaves = m.leaves();
    const std::string tool = !o.tool.empty() ? o.tool : leaves.empty() ? "world" : m.frames[leaves.front()].name;
    const std::optional<model::Target> target = tool == "world" ? model::Target{} : m.find_target(tool);
    if (!target) throw Error("--tool: '" + tool + "' is neither a frame nor a point of chain '" + m.name + "'");
    const std::vector<draw::Sample> samples =
        draw::sample_workspace(runtime, draw::joint_ranges(m, model::parameter_values(m)), *target, o.samples);
    return draw::draw_workspace(samples, view, m.name + ": workspace of " + tool);
}

int draw_command(const DrawOptions& o, std::ostream& out) {
    const model::Model m = load(o.input);
    const std::optional<draw::View> view = draw::parse_view(o.view);
    if (!view) throw Error("--view: unknown view '" + o.view + "'");
    const rt::Model runtime = model::to_runtime(m, model::parameter_values(m));
    const std::string title = m.name + ", " + draw::view_name(*view) + " view";
    if (o.workspace) {
        emit::write_files({{o.output, draw::to_svg(workspace(o, m, runtime, *view), title)}});
        out << "wrote " << o.output << " (" << o.samples << " samples)\n";
        return 0;
    }
    std::vector<Eigen::VectorXd> qs;
    for (const std::string& text : o.configurations) qs.push_back(joint_vector(text, m));
    if (qs.empty()) qs.push_back(Eigen::VectorXd::Zero(m.dof()));
    emit::write_files({{o.output, draw::to_svg(draw::draw_chain(runtime, qs, *view, m.name), title)}});
    out << "wrote " << o.output << " (" << m.frames.size() << " frames, " << qs.size() << " configuration"
        << (qs.size() == 1 ? "" : "s") << ")\n";
    return 0;
}

}  // namespace

void add_draw(CLI::App& app, int& exit_code) {
    const auto o = std::make_shared<DrawOptions>();
    CLI::App* command = app.add_subcommand("draw", "draw the chain as SVG: frames, links, joints, points, loops");
    add_input(*command, o->input);
    command->add_option("--q", o->configurations, "joint values v1,v2,... (repeatable: drawn overlaid; default: all 0)")
        ->allow_extra_args(false);
    command->add_option("--view", o->view, "iso (default), front (x right, z up), side (y right, z up), top (x right, y up)")
        ->check(CLI::IsMember(draw::view_names()));
    command->add_flag("--workspace", o->workspace, "map the tool positions of random configurations within the joint limits");
    command->add_option("--samples", o->samples, "with --workspace: how many configurations (default 100000)");
    command->add_option("--tool", o->tool, "with --workspace: the frame or point mapped (default: the first leaf frame)");
    command->add_option("-o,--output", o->output, "the SVG file to write")->required();
    command->callback([o, &exit_code] { exit_code = draw_command(*o, std::cout); });
}

}  // namespace kingen::cli
