// The named views of a drawing: orthographic projections of world coordinates onto the page.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace kingen::draw {

enum class View { iso, front, side, top };

// "iso", "front", "side", "top": the names the command line takes, in that order.
const std::vector<std::string>& view_names();
std::optional<View> parse_view(const std::string& name);
const std::string& view_name(View view);

// The page's axes in world coordinates: `right` to the right, `up` upwards, both unit and orthogonal.
// front: x right, z up (looking along +y); side: y right, z up (along -x); top: x right, y up (along -z);
// iso: looking along -(1, 1, 1), z up.
struct Basis {
    Eigen::Vector3d right, up;
};
Basis basis(View view);

}  // namespace kingen::draw
