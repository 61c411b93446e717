// Composes a chain's drawing: the scenes of all configurations laid out on one page, then the page's furniture.
#include "kingen/draw/chain_drawing.hpp"

#include "kingen/draw/joint_glyph.hpp"
#include "kingen/draw/labels.hpp"
#include "kingen/draw/layout.hpp"
#include "kingen/draw/scale_bar.hpp"
#include "kingen/draw/scene.hpp"
#include "kingen/draw/triad.hpp"

#include <fmt/format.h>

#include <array>

namespace kingen::draw {
namespace {

// Link colours of the configurations, in turn.
const std::array<std::string, 6> configuration_colours = {"#7f7f7f", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};
const std::string closure_colour = "#9467bd";
constexpr double plot_size = 560;
constexpr double line = 14;  // between the lines of the q legend

std::string joint_values(const Eigen::VectorXd& q, const char* separator, const char* format) {
    std::string s;
    for (Eigen::Index i = 0; i < q.size(); ++i) s += (i ? separator : "") + fmt::format(format, q[i]);
    return s;
}

void configuration(Canvas& canvas, const Layout& layout, const rt::Model& model, const Scene& s, int k) {
    const std::string& colour = configuration_colours[static_cast<std::size_t>(k) % configuration_colours.size()];
    const auto origin = [&](std::size_t f) { return layout.at(s.poses[f].block<3, 1>(0, 3)); };
    canvas.begin_group({{"class", "links"}});
    for (std::size_t f = 1; f < model.frames.size(); ++f)
        canvas.line(origin(static_cast<std::size_t>(model.frames[f].parent)), origin(f), {colour, 4, false});
    for (const rt::Point& p : model.points)
        canvas.line(origin(static_cast<std::size_t>(p.frame)), layout.at(s.points[&p - model.points.data()]), {colour, 2, false});
    canvas.end_group();
    for (std::size_t l = 0; l < s.closures.size(); ++l) {
        canvas.begin_group({{"class", "closure"}, {"data-loop", model.loops[l].name}});
        canvas.line(layout.at(s.closures[l].first), layout.at(s.closures[l].second), {closure_colour, 1.5, true});
        canvas.end_group();
    }
    for (const JointAxis& j : s.joints) joint_glyph(canvas, layout, j);
    for (std::size_t f = 0; f < model.frames.size(); ++f) triad(canvas, layout, s.poses[f], model.frames[f].name, k);
    for (std::size_t p = 0; p < model.points.size(); ++p) {
        canvas.begin_group({{"class", "point"}, {"data-point", model.points[p].name}, {"data-configuration", std::to_string(k)}});
        canvas.circle(layout.at(s.points[p]), 3.5, "#000000");
        canvas.end_group();
    }
}

}  // namespace

Canvas draw_chain(const rt::Model& model, const std::vector<Eigen::VectorXd>& configurations, View view,
                  const std::string& chain_name) {
    std::vector<Scene> scenes;
    std::vector<Eigen::Vector3d> positions;
    for (const Eigen::VectorXd& q : configurations) {
        scenes.push_back(scene(model, q));
        const std::vector<Eigen::Vector3d> p = scenes.back().positions();
        positions.insert(positions.end(), p.begin(), p.end());
    }
    const Margins margins{50, 130, 56 + line * static_cast<double>(configurations.size()), 60};
    const Layout layout(view, positions, margins, plot_size);
    Canvas canvas(layout.width(), layout.height());
    for (std::size_t k = 0; k < scenes.size(); ++k) {
        const int index = static_cast<int>(k);
        canvas.begin_group({{"class", "configuration"}, {"data-configuration", std::to_string(index)},
                            {"data-q", joint_values(configurations[k], ",", "{}")}});
        configuration(canvas, layout, model, scenes[k], index);
        canvas.end_group();
    }
    canvas.begin_group({{"class", "labels"}});
    Labels labels(11);
    for (std::size_t f = 0; f < model.frames.size(); ++f) labels.place(canvas, layout.at(scenes[0].poses[f].block<3, 1>(0, 3)), model.frames[f].name);
    for (std::size_t p = 0; p < model.points.size(); ++p) labels.place(canvas, layout.at(scenes[0].points[p]), model.points[p].name, "#555555");
    canvas.end_group();

    canvas.begin_group({{"class", "view"}, {"data-view", view_name(view)}});
    canvas.text({12, 22}, chain_name + ": " + view_name(view) + " view", 15);
    for (std::size_t k = 0; k < configurations.size(); ++k)
        canvas.text({12, 40 + line * static_cast<double>(k)}, "q = (" + joint_values(configurations[k], ", ", "{:.4g}") + ")", 11,
                    configuration_colours[k % configuration_colours.size()]);
    canvas.end_group();
    scale_bar(canvas, layout, {20, layout.height() - 20});
    const std::array<const char*, 3> axes = {"x", "y", "z"};
    for (std::size_t a = 0; a < 3; ++a)
        canvas.text({layout.width() - 60 + 16 * static_cast<double>(a), layout.height() - 16}, axes[a], 12, axis_colours[a]);
    return canvas;
}

}  // namespace kingen::draw
