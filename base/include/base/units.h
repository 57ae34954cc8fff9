// units.h: the one definition of pi and of the degree/radian conversions every layer uses.
#pragma once
#include <numbers>

namespace pl {
inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;
constexpr double deg_to_rad(double deg) { return deg * kDegToRad; }
constexpr double rad_to_deg(double rad) { return rad * kRadToDeg; }
} // namespace pl
