// Numeric constants shared across the libraries: angle conversions, named by what they multiply
// (degrees = radians · kDegPerRad), and the NaN that marks a missing value (DLTdv writes NaN for
// a point a camera did not see; our tables do the same).
#pragma once

#include <limits>
#include <numbers>

namespace hoverlab {

inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

}  // namespace hoverlab
