#include "control/avoidance.h"

#include <algorithm>
#include <cmath>

namespace shoal {

namespace {
// Rays whose bearing is within this of the heading see what lies ahead: the
// e-puck's +-0.30 and +-0.80 rad sensors. Only they slow the robot.
constexpr double kFrontHalfAngle = 1.0;
// The share of d_avoid left free where the robot stops for what it sees ahead.
constexpr double kStopGap = 0.3;

// Proximity of one ray in [0, 1]: 0 at d_avoid and beyond, 1 at kStopGap
// of d_avoid (or closer). Non-finite readings (a broken sensor) count as
// "nothing seen".
double proximity(double free_distance, double d_avoid) {
  if (std::isnan(free_distance) || !(d_avoid > 0)) return 0.0;
  const double stop = kStopGap * d_avoid;
  return std::clamp((d_avoid - free_distance) / (d_avoid - stop), 0.0, 1.0);
}
}  // namespace

// Behaviour, and why:
// - Nothing below d_avoid: the command passes unchanged (active = false). The
//   layer must never disturb a formation, whose gaps all exceed d_avoid.
// - Turn: each side (left: positive bearings, right: negative) is rated by its
//   most pressing ray, proximity weighted by (1 + cos bearing) / 2, so an
//   obstacle ahead counts fully, one abeam half and one behind almost nothing
//   (turning cannot move the robot away from what is behind it, and driving on
//   does). The robot adds a turn of gain_turn times the larger rating, away
//   from that side; on a tie it turns right, so two robots meeting head-on
//   both swerve right and pass, rather than freezing nose to nose.
// - Speed: scaled by (1 - front proximity), the largest proximity among the
//   front rays, so the robot reaches v = 0 with kStopGap of d_avoid still
//   free of what it sees ahead: stopping at contact, a robot pushed on by its
//   formation or its route ended touching (a collision at 2 r), which was
//   most of the contacts with more than two troops. It never reverses
//   (v >= 0). The turn is added before the curvature cap of saturate(), so as
//   v falls the turn shrinks with it to the tightest forward arc; there is no
//   turning on the spot.
// - Every output is finite for finite input, whatever the rays report.
Avoided avoid_collisions(const Twist& desired, const RayReadings& rays, const AvoidanceParams& p) {
  Avoided out{desired, false};
  double left = 0, right = 0, front = 0;
  for (std::size_t k = 0; k < rays.size(); ++k) {
    if (!(rays[k] < p.d_avoid)) continue;  // also skips NaN
    const double prox = proximity(rays[k], p.d_avoid);
    out.active = true;
    const double bearing = kRayBearings[k];
    const double weighted = prox * 0.5 * (1.0 + std::cos(bearing));
    if (bearing > 0) {
      left = std::max(left, weighted);
    } else {
      right = std::max(right, weighted);
    }
    if (std::abs(bearing) < kFrontHalfAngle) front = std::max(front, prox);
  }
  if (!out.active) return out;
  const double turn_sign = right > left ? 1.0 : -1.0;  // away from the worse side
  const double v = std::isfinite(desired.v) ? std::max(0.0, desired.v) : 0.0;
  const double w = std::isfinite(desired.w) ? desired.w : 0.0;
  out.u.v = v * (1.0 - front);
  out.u.w = w + turn_sign * p.gain_turn * std::max(left, right);
  return out;
}

}  // namespace shoal
