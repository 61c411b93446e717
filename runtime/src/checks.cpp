// The checked entry points' argument checks, with messages that name the function and the bad value.
#include "checks.hpp"

#include <cstddef>
#include <stdexcept>
#include <string>

namespace kingen::rt::detail {

namespace {

void check_index(const char* function, const char* what, int index, std::size_t count) {
    if (index < 0 || static_cast<std::size_t>(index) >= count)
        throw std::invalid_argument(std::string(function) + ": " + what + " index " + std::to_string(index) +
                                    " is outside [0, " + std::to_string(count) + ")");
}

}  // namespace

void check_frame(const char* function, int frame, const Model& model) {
    check_index(function, "frame", frame, model.frames.size());
}

void check_point(const char* function, int point, const Model& model) {
    check_index(function, "point", point, model.points.size());
}

void check_joint_vector(const char* function, const char* name, Eigen::Index size, const Model& model) {
    if (size != model.dof())
        throw std::invalid_argument(std::string(function) + ": " + name + " has " + std::to_string(size) +
                                    " entries, but the model has " + std::to_string(model.dof()) + " joints");
}

}  // namespace kingen::rt::detail
