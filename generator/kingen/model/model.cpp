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

std::vector<int> Model::leaves() const {
    std::vector<bool> parent(frames.size(), false);
    for (const Frame& f : frames)
        if (f.parent >= 0) parent[f.parent] = true;
    std::vector<int> out;
    for (std::size_t f = 1; f < frames.size(); ++f)
        if (!parent[f]) out.push_back(static_cast<int>(f));
    return out;
}

std::vector<int> Model::path_from_root(int frame) const {
    std::vector<int> path;
    for (int f = frame; f > 0; f = frames[f].parent) path.push_back(f);
    std::reverse(path.begin(), path.end());
    return path;
}

const std::string& Model::name_of(const Target& t) const {
    return t.kind == Target::Kind::frame ? frames[t.index].name : points[t.index].name;
}

std::optional<Target> Model::find_target(const std::string& name) const {
    if (const int f = frame_index(name); f > 0) return Target{Target::Kind::frame, f};
    if (const int p = point_index(name); p >= 0) return Target{Target::Kind::point, p};
    return std::nullopt;
}

int Model::constraint_count() const {
    int m = 0;
    for (const Loop& l : loops) m += static_cast<int>(l.components.size());
    return m;
}

GiNaC::exmap Model::parameter_values() const {
    GiNaC::exmap values;
    for (const Parameter& p : parameters) values[p.symbol] = p.value;
    return values;
}

GiNaC::exmap Model::fixed_parameter_values() const {
    GiNaC::exmap values;
    for (const Parameter& p : parameters)
        if (p.fixed) values[p.symbol] = p.value;
    return values;
}

}  // namespace kingen::model
