#pragma once

#include <numbers>

// Units at every interface: millimetres and degrees. Radians live inside the maths only, and
// names say which one a value carries (angle_deg, angle_rad, length_mm).
namespace turmell::geometry {

inline constexpr double kPi = std::numbers::pi;

constexpr double degToRad(double angle_deg) { return angle_deg * kPi / 180.0; }
constexpr double radToDeg(double angle_rad) { return angle_rad * 180.0 / kPi; }

}  // namespace turmell::geometry
