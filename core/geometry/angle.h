#pragma once
#include <cmath>
#include <numbers>

namespace shoal {

inline constexpr double kPi = std::numbers::pi;

/// Wraps an angle (rad) into [-pi, pi).
inline double wrap_pi(double a) {
  double r = std::fmod(a + kPi, 2.0 * kPi);
  if (r < 0) r += 2.0 * kPi;
  return r - kPi;
}

/// Wraps an angle (rad) into [0, 2 pi).
inline double wrap_2pi(double a) {
  double r = std::fmod(a, 2.0 * kPi);
  if (r < 0) r += 2.0 * kPi;
  return r;
}

}  // namespace shoal
