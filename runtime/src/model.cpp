// Model's member functions: affine joint amounts and rates, name lookup and validation for the front end.
#include "kingen/rt/model.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace kingen::rt {

namespace {

// start + sum_k coefficient_k * v[joint_k], accumulated left to right.
double accumulate(double start, const std::vector<std::pair<int, double>>& terms,
                  const Eigen::Ref<const Eigen::VectorXd>& v) {
    for (const auto& [joint, coefficient] : terms) {
        assert(joint >= 0 && joint < v.size());
        start += coefficient * v[joint];
    }
    return start;
}

template <typename Named>
int index_of(const std::vector<Named>& items, std::string_view name) {
    const auto it = std::find_if(items.begin(), items.end(), [&](const Named& item) { return item.name == name; });
    return it == items.end() ? -1 : static_cast<int>(it - items.begin());
}

[[noreturn]] void invalid(const std::string& what) { throw std::invalid_argument("kingen::rt::Model: " + what); }

// Six significant digits in any magnitude (std::to_string would print 0.000000 for 5e-11).
std::string text(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

std::string describe(const Frame& frame, std::size_t index) {
    return "frame " + std::to_string(index) + " ('" + frame.name + "')";
}

}  // namespace

double Affine::operator()(const Eigen::Ref<const Eigen::VectorXd>& q) const { return accumulate(constant, terms, q); }
double Affine::rate(const Eigen::Ref<const Eigen::VectorXd>& qdot) const { return accumulate(0.0, terms, qdot); }

int Model::frame_index(std::string_view name) const { return index_of(frames, name); }
int Model::point_index(std::string_view name) const { return index_of(points, name); }

void Model::validate() const {
    // Rodrigues needs a unit axis; 1e-12 admits rounding of a normalized axis, not a sloppy one.
    constexpr double unit_tolerance = 1e-12;
    // The world is the identity: no parent, no motions.
    if (frames.empty() || frames[0].parent != -1 || !frames[0].motions.empty())
        invalid("frames[0] must be the root \"world\" (parent -1, no motions)");
    for (std::size_t f = 0; f < frames.size(); ++f) {
        const Frame& frame = frames[f];
        if (f > 0 && (frame.parent < 0 || static_cast<std::size_t>(frame.parent) >= f))
            invalid(describe(frame, f) + " has parent " + std::to_string(frame.parent) +
                    ", which is not an earlier frame");
        for (std::size_t m = 0; m < frame.motions.size(); ++m) {
            const Motion& motion = frame.motions[m];
            const std::string where = describe(frame, f) + ", motion " + std::to_string(m);
            const double deviation = std::abs(motion.axis.norm() - 1.0);
            if (!(deviation <= unit_tolerance))
                invalid(where + ": axis is not a unit vector (|norm - 1| = " + text(deviation) + ")");
            for (const auto& [joint, coefficient] : motion.amount.terms)
                if (joint < 0 || joint >= dof())
                    invalid(where + ": joint index " + std::to_string(joint) + " is outside [0, " +
                            std::to_string(dof()) + ")");
        }
    }
    for (const Point& point : points)
        if (point.frame < 0 || static_cast<std::size_t>(point.frame) >= frames.size())
            invalid("point '" + point.name + "' lies in frame " + std::to_string(point.frame) +
                    ", which does not exist");
}

}  // namespace kingen::rt
