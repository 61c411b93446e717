// Number texts for imported robot descriptions: shortest decimals, and angles snapped to multiples of pi/12.
#include "kingen/urdf/exact_angle.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <numeric>

namespace kingen::urdf {

std::string decimal(double value) { return fmt::format("{}", value == 0 ? 0.0 : value); }

std::string exact_angle(double radians) {
    const long double step = std::acos(-1.0L) / 12;
    // Beyond a million radians no joint angle is meant, and k would not fit the integer below.
    if (!(std::fabs(radians) < 1e6)) return decimal(radians);
    const long double k = std::round(radians / step);
    if (!(std::fabs(radians - k * step) <= exact_angle_tolerance)) return decimal(radians);
    const long long twelfths = static_cast<long long>(k);
    if (twelfths == 0) return "0";
    const long long divisor = std::gcd(std::llabs(twelfths), 12LL);
    const long long numerator = twelfths / divisor, denominator = 12 / divisor;
    std::string text = numerator == 1 ? "pi" : numerator == -1 ? "-pi" : fmt::format("{}*pi", numerator);
    if (denominator != 1) text += fmt::format("/{}", denominator);
    return text;
}

}  // namespace kingen::urdf
