// Numbers on the command line: joint values "v1,v2,..." (--q) and single values (--param name=value).
#pragma once

#include "kingen/model/model.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace kingen::cli {

// A finite number, or kingen::Error "<what> '<text>' is not a finite number".
double parse_number(const std::string& text, const std::string& what);

// "v1,v2,..." as numbers (empty text: none).
std::vector<double> split_numbers(const std::string& text);

// --q's text as a configuration of `model`: kingen::Error unless it gives model.dof() values.
Eigen::VectorXd joint_vector(const std::string& text, const model::Model& model);

}  // namespace kingen::cli
