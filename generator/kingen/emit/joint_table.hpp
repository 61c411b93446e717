// The joints' facts that the C++ and the C header both list: their names as written, limits, mimic joints.
#pragma once

#include "kingen/model/model.hpp"

#include <string>
#include <vector>

namespace kingen::emit {

// Each list is comma-separated, in joint order; the literals are the same in C and C++.
struct JointTable {
    std::string meaning;  // q[0] = q1, q[1] = q2
    std::string names;    // "q1", "q2": as the spec's robot description writes them (urdf_name), else the spec's
    std::string lower, upper, velocity;  // at the parameters' defaults; `infinity` (negated for lower) where none
    std::vector<std::string> mimics;     // "name", master index, multiplier, offset
};

// `infinity` is the target language's spelling of +inf.
JointTable joint_table(const model::Model& model, const std::string& infinity);

// The comments above the lists, one wording for both headers.
extern const char* const joint_names_note;
extern const char* const limits_note;
extern const char* const mimic_note;

}  // namespace kingen::emit
