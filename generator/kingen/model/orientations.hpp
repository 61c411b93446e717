// The orientation parametrisations a spec may ask for in `outputs: [{orientation: F, as: ...}]`.
#pragma once

#include <string>
#include <vector>

namespace kingen::model {

// The twelve Euler sequences (moving axes), "rpy" (roll, pitch, yaw about the fixed axes x, y, z),
// "quaternion" and "axis_angle".
inline const std::vector<std::string>& orientation_names() {
    static const std::vector<std::string> names = {"xyx", "xyz", "xzx", "xzy", "yxy", "yxz", "yzx", "yzy", "zxy",
                                                   "zxz", "zyx", "zyz", "rpy", "quaternion", "axis_angle"};
    return names;
}

inline bool is_orientation(const std::string& as) {
    for (const std::string& n : orientation_names())
        if (n == as) return true;
    return false;
}

}  // namespace kingen::model
