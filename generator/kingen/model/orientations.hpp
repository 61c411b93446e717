// The orientation parametrisations a spec may ask for in `outputs: [{orientation: F, as: ...}]`, parsed once.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kingen::model {

// One of the twelve Euler sequences R_i(a) R_j(b) R_k(c) about moving axes, roll-pitch-yaw (the sequence
// zyx with its angles listed in reverse: (roll, pitch, yaw) about the fixed axes x, y, z), a quaternion or
// an axis and angle.
struct Parametrisation {
    enum class Kind { euler, rpy, quaternion, axis_angle };
    Kind kind = Kind::quaternion;
    std::array<int, 3> axes{};  // euler and rpy: the axes i, j, k of the three rotations (0 = x, 1 = y, 2 = z)

    bool angles() const { return kind == Kind::euler || kind == Kind::rpy; }
    bool proper() const { return angles() && axes[0] == axes[2]; }  // xyx, ..., zyz; else Tait-Bryan
    bool operator==(const Parametrisation& o) const { return kind == o.kind && axes == o.axes; }
};

// Every parametrisation, in the order they are listed to the user.
const std::vector<Parametrisation>& parametrisations();

// "zyz" -> the Euler sequence z, y, z; nullopt for an unknown name.
std::optional<Parametrisation> parse_parametrisation(std::string_view name);

// The name a spec and --as use, e.g. "zyz", "rpy", "quaternion"; also the suffix of the generated function.
const std::string& to_string(const Parametrisation& p);

// Every name, comma-separated, for error messages.
std::string parametrisation_names();

}  // namespace kingen::model
