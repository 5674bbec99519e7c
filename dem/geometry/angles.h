#pragma once
// Angle conversion used by the geometry inputs (the paper quotes baffle twists in degrees).
#include <numbers>

namespace tribo::geometry {

// theta [rad] = theta [deg] * pi / 180.
constexpr double deg_to_rad(double degrees) { return degrees * std::numbers::pi / 180.0; }

// theta [deg] = theta [rad] * 180 / pi.
constexpr double rad_to_deg(double radians) { return radians * 180.0 / std::numbers::pi; }

}  // namespace tribo::geometry
