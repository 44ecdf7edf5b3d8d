#pragma once
#include <cmath>

#include "geometry/angle.h"
#include "geometry/pose.h"

namespace shoal {

/// Exact integration of the unicycle over dt (s) with constant twist: an arc of
/// a circle when w != 0, a straight segment when w == 0 (|w dt| < 1e-9 is
/// treated as straight with the second-order correction). Never Euler.
/// Inline: the simulator calls it for every robot on every step.
inline Pose2 integrate_unicycle(const Pose2& p, const Twist& u, double dt) {
  // Exact arc in chord form: the robot moves by the chord 2 (v/w) sin(w dt / 2)
  // along the mid-step heading theta + w dt / 2. Written with sinc(h) =
  // sin(h)/h, h = w dt / 2, so that w -> 0 is continuous with the straight line
  // and no v/w blows up; below |w dt| < 1e-9 sinc uses its Taylor expansion.
  const double h = 0.5 * u.w * dt;
  const double sinc = std::abs(2.0 * h) < 1e-9 ? 1.0 - h * h / 6.0 : std::sin(h) / h;
  const double chord = u.v * dt * sinc;
  const double mid = p.theta + h;
  Pose2 out;
  out.x = p.x + chord * std::cos(mid);
  out.y = p.y + chord * std::sin(mid);
  out.theta = wrap_pi(p.theta + u.w * dt);
  return out;
}

}  // namespace shoal
