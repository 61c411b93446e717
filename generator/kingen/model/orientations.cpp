// The table of orientation parametrisations and their names: the one place a name is made or parsed.
#include "kingen/model/orientations.hpp"

#include <stdexcept>
#include <utility>

namespace kingen::model {
namespace {

using Named = std::pair<std::string, Parametrisation>;

const std::vector<Named>& table() {
    static const std::vector<Named> named = [] {
        std::vector<Named> out;
        // The twelve sequences ijk with no axis twice in a row, in alphabetical order (xyx, xyz, ..., zyz).
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 3; ++k)
                    if (i != j && j != k) {
                        const std::string name{char('x' + i), char('x' + j), char('x' + k)};
                        out.push_back({name, {Parametrisation::Kind::euler, {i, j, k}}});
                    }
        out.push_back({"rpy", {Parametrisation::Kind::rpy, {2, 1, 0}}});
        out.push_back({"quaternion", {Parametrisation::Kind::quaternion, {}}});
        out.push_back({"axis_angle", {Parametrisation::Kind::axis_angle, {}}});
        return out;
    }();
    return named;
}

}  // namespace

const std::vector<Parametrisation>& parametrisations() {
    static const std::vector<Parametrisation> all = [] {
        std::vector<Parametrisation> out;
        for (const Named& n : table()) out.push_back(n.second);
        return out;
    }();
    return all;
}

std::optional<Parametrisation> parse_parametrisation(std::string_view name) {
    for (const Named& n : table())
        if (n.first == name) return n.second;
    return std::nullopt;
}

const std::string& to_string(const Parametrisation& p) {
    for (const Named& n : table())
        if (n.second == p) return n.first;
    throw std::logic_error("a parametrisation outside the table");
}

std::string parametrisation_names() {
    std::string list;
    for (const Named& n : table()) list += (list.empty() ? "" : ", ") + n.first;
    return list;
}

}  // namespace kingen::model
