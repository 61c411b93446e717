// The text of a number read from a robot description: its shortest decimal, and for angles the exact multiple
// of pi/12 it stands for.
#pragma once

#include <string>

namespace kingen::urdf {

// The shortest decimal that reads back as `value` ("0.089159", "1.5708", "1e-05"); -0 is "0".
std::string decimal(double value);

// How far from a multiple of pi/12 an angle may be and still be taken as that multiple, in radians.
constexpr double exact_angle_tolerance = 1e-9;

// An angle as kingen should read it. URDF files write pi/2 as truncated decimals such as 1.57079632679, and
// kingen takes a decimal as the exact rational it denotes: the generated code then carries sin/cos of a
// rational instead of 0 and 1, costing 25-100 % more operations and making symbolic printing very slow. So an
// angle within exact_angle_tolerance of k*pi/12 becomes that multiple, written reduced ("pi/2", "-7*pi/6",
// "2*pi", "0"): 1.57079632679 is 4.9e-12 from pi/2, and 1e-9 rad is a nanometre at a metre's reach. Anything
// farther stays the decimal the file wrote: 1.5708 is 3.7e-6 from pi/2, and snapping it would move an xArm6's
// flange by 3.1e-6 m, a different robot from the one the file describes.
std::string exact_angle(double radians);

}  // namespace kingen::urdf
