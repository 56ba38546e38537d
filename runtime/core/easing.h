// Easing curves shared by every envelope in the project (expressions, gaze, head movements,
// blends): C¹ at both ends, so nothing starts or stops with a jerk.
#pragma once

#include <algorithm>

namespace avatara {

// 3x² − 2x³ of x clamped to [0, 1].
template <typename T>
constexpr T smoothstep(T x) {
  x = std::clamp(x, T(0), T(1));
  return x * x * (T(3) - T(2) * x);
}

// 0 at `from`, 1 at `to`, smooth between (either order).
template <typename T>
constexpr T smoothstep(T from, T to, T x) {
  return to == from ? T(x >= to) : smoothstep((x - from) / (to - from));
}

}  // namespace avatara
