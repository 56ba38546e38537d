// Angles: one π for the whole project, and the conversions. Files and users speak degrees
// (BVH channels, muscle zones, rotator limits); everything computed is in radians.
#pragma once

#include <numbers>

namespace avatara {

inline constexpr double kPi = std::numbers::pi;
inline constexpr float kPiF = std::numbers::pi_v<float>;
inline constexpr float kDegree = kPiF / 180.0f;  // radians per degree

constexpr float radians(float degrees) { return degrees * kDegree; }
constexpr double radians(double degrees) { return degrees * (kPi / 180.0); }
constexpr float degrees(float radians) { return radians / kDegree; }
constexpr double degrees(double radians) { return radians * (180.0 / kPi); }

}  // namespace avatara
