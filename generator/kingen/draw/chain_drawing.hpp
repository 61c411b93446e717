// The drawing of a chain at one or more configurations (overlaid): every frame's triad, the links between
// parent and child origins, the joints' glyphs, the points, the loop closures dashed, a scale bar and the view.
#pragma once

#include "kingen/draw/canvas.hpp"
#include "kingen/draw/view.hpp"

#include <kingen/rt/model.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace kingen::draw {

// Each configuration in a group <g class="configuration" data-configuration=k data-q="v1,v2,...">; the first
// configuration's frames and points labelled. `configurations` is not empty, each of model.dof() values.
Canvas draw_chain(const rt::Model& model, const std::vector<Eigen::VectorXd>& configurations, View view,
                  const std::string& chain_name);

}  // namespace kingen::draw
