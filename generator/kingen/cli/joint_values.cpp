// Reading the command line's numbers.
#include "kingen/cli/joint_values.hpp"

#include "kingen/error.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

namespace kingen::cli {

double parse_number(const std::string& text, const std::string& what) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
        throw Error(what + " '" + text + "' is not a finite number");
    return v;
}

std::vector<double> split_numbers(const std::string& text) {
    std::vector<double> out;
    if (text.empty()) return out;
    for (std::size_t start = 0;;) {
        const std::size_t comma = text.find(',', start);
        out.push_back(parse_number(text.substr(start, comma - start), "joint value"));
        if (comma == std::string::npos) return out;
        start = comma + 1;
    }
}

Eigen::VectorXd joint_vector(const std::string& text, const model::Model& model) {
    const std::vector<double> values = split_numbers(text);
    if (static_cast<int>(values.size()) != model.dof())
        throw Error(fmt::format("chain '{}' has {} joints, --q gave {} values", model.name, model.dof(), values.size()));
    return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace kingen::cli
