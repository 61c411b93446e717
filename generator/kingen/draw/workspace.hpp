// The workspace map: the tool positions of many random configurations within the joint limits, projected on a view
// and coloured by manipulability, binned into cells of the page so that the drawing stays small.
#pragma once

#include "kingen/draw/canvas.hpp"
#include "kingen/draw/view.hpp"
#include "kingen/model/model.hpp"

#include <kingen/rt/model.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace kingen::draw {

inline constexpr int default_samples = 100000;

struct Sample {
    Eigen::Vector3d position;
    double manipulability;  // of the position Jacobian J_v: sqrt(det(J_v J_vᵀ)), or sqrt(det(J_vᵀ J_v)) below 3 joints
};

// Each joint's sampling range: its limits at the parameters' values; [-pi, pi] for a revolute joint without.
// kingen::Error for a prismatic joint without limits.
std::vector<std::pair<double, double>> joint_ranges(const model::Model& model, const GiNaC::exmap& parameters);

// `count` configurations uniform in the ranges, from a fixed seed (the same samples in every run and on every
// machine), evaluated by the runtime at the frame origin or point `tool`.
std::vector<Sample> sample_workspace(const rt::Model& model, const std::vector<std::pair<double, double>>& ranges,
                                     const model::Target& tool, int count);

// The map: <g class="workspace" data-cell=C> of rects, each a run of C × C cells in one row that hold samples of one
// colour level (the mean manipulability of a cell's samples); the world origin as <g class="origin">, a colour bar, a
// scale bar and the view.
Canvas draw_workspace(const std::vector<Sample>& samples, View view, const std::string& title);

}  // namespace kingen::draw
