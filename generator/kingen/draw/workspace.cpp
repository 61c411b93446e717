// Sampling with the runtime, and the binned map.
#include "kingen/draw/workspace.hpp"

#include "kingen/draw/colour_map.hpp"
#include "kingen/draw/layout.hpp"
#include "kingen/draw/scale_bar.hpp"
#include "kingen/symbolic/print_text.hpp"

#include <kingen/rt/data.hpp>
#include <kingen/rt/jacobian.hpp>
#include <kingen/rt/singularity.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

namespace kingen::draw {
namespace {

constexpr double pi = 3.141592653589793;
constexpr double cell = 5;         // drawing units
constexpr double plot_size = 450;  // drawing units along the longer side
constexpr std::uint64_t seed = 14;

double number(const GiNaC::ex& e, const GiNaC::exmap& parameters) {
    return GiNaC::ex_to<GiNaC::numeric>(e.subs(parameters).evalf()).to_double();
}

// A double in [0, 1) from 53 random bits: the same on every standard library (uniform_real_distribution is not).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

std::vector<std::pair<double, double>> joint_ranges(const model::Model& m, const GiNaC::exmap& parameters) {
    std::vector<std::pair<double, double>> ranges;
    for (const model::Joint& j : m.joints) {
        if (j.limits) ranges.emplace_back(number(j.limits->first, parameters), number(j.limits->second, parameters));
        else if (j.type == model::Joint::Type::revolute) ranges.emplace_back(-pi, pi);
        else throw Error("the workspace samples joints within their limits; prismatic joint '" + j.name + "' has none");
    }
    return ranges;
}

std::vector<Sample> sample_workspace(const rt::Model& model, const std::vector<std::pair<double, double>>& ranges,
                                     const model::Target& tool, int count) {
    rt::Data data(model);
    rt::Jacobian J(6, model.dof());
    Eigen::VectorXd q(model.dof());
    std::mt19937_64 rng(seed);
    std::vector<Sample> samples;
    samples.reserve(static_cast<std::size_t>(count));
    const bool frame = tool.kind == model::Target::Kind::frame;
    for (int k = 0; k < count; ++k) {
        for (int i = 0; i < model.dof(); ++i) q[i] = ranges[i].first + (ranges[i].second - ranges[i].first) * unit(rng);
        // The Jacobians evaluate forward kinematics into data first.
        if (frame) rt::frame_jacobian(model, data, q, tool.index, J);
        else rt::point_jacobian(model, data, q, tool.index, J);
        const Eigen::Vector3d p = frame ? Eigen::Vector3d(data.poses[tool.index].block<3, 1>(0, 3)) : data.positions[tool.index];
        samples.push_back({p, model.dof() > 0 ? rt::manipulability(J.topRows(3)) : 0.0});
    }
    return samples;
}

Canvas draw_workspace(const std::vector<Sample>& samples, View view, const std::string& title) {
    std::vector<Eigen::Vector3d> positions;
    double largest = 0;
    for (const Sample& s : samples) {
        positions.push_back(s.position);
        largest = std::max(largest, s.manipulability);
    }
    const Layout layout(view, positions, Margins{40, 150, 60, 50}, plot_size);
    Canvas canvas(layout.width(), layout.height());

    // Cells on a grid of whole drawing units: the sum and count of the manipulability of the samples in each.
    std::map<std::pair<long, long>, std::pair<double, int>> cells;  // (row, column) -> (sum, count)
    for (const Sample& s : samples) {
        const Vec2 at = layout.at(s.position);
        auto& [sum, n] = cells[{std::lround(std::floor(at.y() / cell)), std::lround(std::floor(at.x() / cell))}];
        sum += s.manipulability;
        ++n;
    }
    canvas.begin_group({{"class", "workspace"}, {"data-cell", coordinate(cell)}});
    for (auto run = cells.begin(); run != cells.end();) {
        const auto level = [&](const auto& c) { return largest > 0 ? colour_level(c.second.first / c.second.second, largest) : 0; };
        auto end = std::next(run);
        long columns = 1;
        while (end != cells.end() && end->first.first == run->first.first && end->first.second == run->first.second + columns &&
               level(*end) == level(*run)) {
            ++end;
            ++columns;
        }
        canvas.rect(Vec2(static_cast<double>(run->first.second), static_cast<double>(run->first.first)) * cell,
                    Vec2(static_cast<double>(columns) * cell, cell), level_colour(level(*run)));
        run = end;
    }
    canvas.end_group();

    const Vec2 o = layout.origin();
    const Pen cross{"#d62728", 1.5, false};
    canvas.begin_group({{"class", "origin"}});
    canvas.line(o - Vec2(6, 0), o + Vec2(6, 0), cross);
    canvas.line(o - Vec2(0, 6), o + Vec2(0, 6), cross);
    canvas.text(o + Vec2(7, -5), "world", 11, cross.colour);
    canvas.end_group();

    colour_bar(canvas, Vec2(layout.width() - 110, 80), Vec2(16, 200), "\u221Adet(J\u1D65 J\u1D65\u1D40)", "0",
               fmt::format("{:.3g}", largest));
    canvas.begin_group({{"class", "view"}, {"data-view", view_name(view)}});
    canvas.text({12, 22}, title + ", " + view_name(view) + " view", 15);
    canvas.text({12, 40}, fmt::format("{} random configurations within the joint limits, coloured by manipulability", samples.size()), 11);
    canvas.end_group();
    scale_bar(canvas, layout, {20, layout.height() - 20});
    return canvas;
}

}  // namespace kingen::draw
