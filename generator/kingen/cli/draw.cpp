// `kingen draw`: an SVG drawing of the chain at given configurations, computed with the runtime.
#include "kingen/cli/commands.hpp"

#include "kingen/cli/joint_values.hpp"
#include "kingen/draw/chain_drawing.hpp"
#include "kingen/draw/svg_writer.hpp"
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
};

int draw_command(const DrawOptions& o, std::ostream& out) {
    const model::Model m = load(o.input);
    const std::optional<draw::View> view = draw::parse_view(o.view);
    if (!view) throw Error("--view: unknown view '" + o.view + "'");
    std::vector<Eigen::VectorXd> qs;
    for (const std::string& text : o.configurations) qs.push_back(joint_vector(text, m));
    if (qs.empty()) qs.push_back(Eigen::VectorXd::Zero(m.dof()));
    const rt::Model runtime = model::to_runtime(m, model::parameter_values(m));
    const draw::Canvas canvas = draw::draw_chain(runtime, qs, *view, m.name);
    emit::write_files({{o.output, draw::to_svg(canvas, m.name + ", " + draw::view_name(*view) + " view")}});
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
    command->add_option("-o,--output", o->output, "the SVG file to write")->required();
    command->callback([o, &exit_code] { exit_code = draw_command(*o, std::cout); });
}

}  // namespace kingen::cli
