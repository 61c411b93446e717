#include "kingen/model/model.hpp"

#include <algorithm>

namespace kingen::model {

int Model::frame_index(const std::string& n) const {
    for (std::size_t i = 0; i < frames.size(); ++i)
        if (frames[i].name == n) return static_cast<int>(i);
    return -1;
}

int Model::point_index(const std::string& n) const {
    for (std::size_t i = 0; i < points.size(); ++i)
        if (points[i].name == n) return static_cast<int>(i);
    return -1;
}

std::vector<int> Model::path_from_root(int frame) const {
    std::vector<int> path;
    for (int f = frame; f > 0; f = frames[f].parent) path.push_back(f);
    std::reverse(path.begin(), path.end());
    return path;
}

int Model::joint_index(const GiNaC::symbol& s) const {
    for (std::size_t i = 0; i < joints.size(); ++i)
        if (joints[i].symbol.is_equal(s)) return static_cast<int>(i);
    return -1;
}

}  // namespace kingen::model
