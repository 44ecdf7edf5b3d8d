#include "control/drive.h"

#include <algorithm>
#include <cmath>

namespace shoal {

WheelSpeeds to_wheels(const Twist& u, double half_axle) {
  return {u.v - half_axle * u.w, u.v + half_axle * u.w};
}

Twist from_wheels(const WheelSpeeds& s, double half_axle) {
  return {0.5 * (s.left + s.right), (s.right - s.left) / (2.0 * half_axle)};
}

namespace {
// 1. Curvature cap |w| <= |v| / b (both wheels turn the same way). With v = 0
// any turn is a turn on the spot, which the cap reduces to nothing.
Twist curvature_capped(const Twist& desired, double b) {
  Twist u = desired;
  const double w_cap = std::abs(u.v) / b;
  if (std::abs(u.w) > w_cap) u.w = std::copysign(w_cap, u.w);
  return u;
}

// 3. One common factor for v and w, so the curvature is kept.
double common_factor(const Twist& u, const DriveLimits& lim) {
  const WheelSpeeds ws = to_wheels(u, lim.half_axle);
  const double wheel = std::max(std::abs(ws.left), std::abs(ws.right));
  double k = 1.0;
  if (wheel > lim.wheel_speed_max) k = std::min(k, lim.wheel_speed_max / wheel);
  if (u.v > lim.v_max) k = std::min(k, lim.v_max / u.v);
  return k;
}
}  // namespace

Twist saturate(const Twist& desired, const DriveLimits& lim) {
  if (!std::isfinite(desired.v) || !std::isfinite(desired.w)) return {};
  Twist u = curvature_capped(desired, lim.half_axle);
  // 2. No reversing while travelling, and no turning on the spot either.
  if (u.v < 0) return {};
  const double k = common_factor(u, lim);
  if (k < 1.0) {
    u.v *= k;
    u.w *= k;
  }
  return u;
}

double drive_share(const Twist& desired, const DriveLimits& lim) {
  if (!std::isfinite(desired.v) || !std::isfinite(desired.w) || desired.v <= 0) return 1.0;
  return common_factor(curvature_capped(desired, lim.half_axle), lim);
}

double speed_ceiling(double kappa, const DriveLimits& lim) {
  return lim.wheel_speed_max / (1.0 + lim.half_axle * std::abs(kappa));
}

}  // namespace shoal
