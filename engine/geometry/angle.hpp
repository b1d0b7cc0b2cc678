// Angles: files give them in degrees, the code works in radians (docs/design.md, "Units"). These are the
// one spelling of pi and of the conversion, for every module from geometry on.
#pragma once

#include <numbers>

namespace apo::geometry {

/// Pi, as a double.
inline constexpr double kPi = std::numbers::pi;

/// Radians of an angle given in degrees.
constexpr double radians(double degrees) { return degrees * (kPi / 180.0); }

/// Degrees of an angle given in radians.
constexpr double degrees(double radians) { return radians * (180.0 / kPi); }

}  // namespace apo::geometry
