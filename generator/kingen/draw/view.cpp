// The named views and their page axes.
#include "kingen/draw/view.hpp"

#include <cmath>

namespace kingen::draw {

const std::vector<std::string>& view_names() {
    static const std::vector<std::string> names = {"iso", "front", "side", "top"};
    return names;
}

std::optional<View> parse_view(const std::string& name) {
    for (std::size_t i = 0; i < view_names().size(); ++i)
        if (view_names()[i] == name) return static_cast<View>(i);
    return std::nullopt;
}

const std::string& view_name(View view) { return view_names()[static_cast<std::size_t>(view)]; }

Basis basis(View view) {
    switch (view) {
        case View::front: return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()};
        case View::side: return {Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
        case View::top: return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
        case View::iso: break;
    }
    // The viewer looks along d = -(1, 1, 1)/sqrt(3); right = d x z, up = right x d.
    const Eigen::Vector3d right = Eigen::Vector3d(-1, 1, 0) / std::sqrt(2.0);
    const Eigen::Vector3d up = Eigen::Vector3d(-1, -1, 2) / std::sqrt(6.0);
    return {right, up};
}

}  // namespace kingen::draw
