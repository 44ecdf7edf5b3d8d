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
// Rays up to this bearing see what lies ahead of or abeam the robot (the
// +-1.57 rad sensors, with a margin for rounding).
constexpr double kAbeam = 1.6;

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
// - The desired turn toward that side is scaled by (1 - the proximity of
//   what the robot sees there ahead of or abeam it): none of it is kept at
//   kStopGap, all of it at d_avoid. Added whole to the turn away, a formation
//   or route pulling hard toward it outweighed the turn away, and the robot
//   slid past a troop-mate 70-80 degrees off its nose, where the front rays
//   barely see it, into contact (eight-random seeds 46 and 81 at 12 troops);
//   dropped whole whatever the proximity, a robot that barely saw a mate on
//   one side stopped turning away from a robot ahead on the other (two-troop
//   sweep a15-r0.5-6x6: 0.102 -> 0.079 m). Toward something behind it, the
//   turn is kept: driving on moves the robot away from it.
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
  double left_near = 0, right_near = 0;  // proximity on the rays not behind abeam
  for (std::size_t k = 0; k < rays.size(); ++k) {
    if (!(rays[k] < p.d_avoid)) continue;  // also skips NaN
    const double prox = proximity(rays[k], p.d_avoid);
    out.active = true;
    const double bearing = kRayBearings[k];
    const double weighted = prox * 0.5 * (1.0 + std::cos(bearing));
    const bool ahead = std::abs(bearing) <= kAbeam;
    if (bearing > 0) {
      left = std::max(left, weighted);
      if (ahead) left_near = std::max(left_near, prox);
    } else {
      right = std::max(right, weighted);
      if (ahead) right_near = std::max(right_near, prox);
    }
    if (std::abs(bearing) < kFrontHalfAngle) front = std::max(front, prox);
  }
  if (!out.active) return out;
  const double turn_sign = right > left ? 1.0 : -1.0;  // away from the worse side
  const double v = std::isfinite(desired.v) ? std::max(0.0, desired.v) : 0.0;
  double w = std::isfinite(desired.w) ? desired.w : 0.0;
  if (turn_sign * w < 0) w *= 1.0 - (turn_sign > 0 ? right_near : left_near);
  out.u.v = v * (1.0 - front);
  out.u.w = w + turn_sign * p.gain_turn * std::max(left, right);
  return out;
}

}  // namespace shoal
