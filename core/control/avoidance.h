#pragma once
#include <array>

#include "geometry/pose.h"

namespace shoal {

/// The e-puck's eight proximity-sensor bearings (rad, from the heading).
inline constexpr std::array<double, 8> kRayBearings = {0.30,  0.80,  1.57,  2.64,
                                                       -2.64, -1.57, -0.80, -0.30};
/// Free distance (m, body surface to obstacle surface) seen along each ray;
/// a ray that sees nothing within range reports the range.
using RayReadings = std::array<double, 8>;

struct AvoidanceParams {
  double ray_range = 0.10;  ///< m
  double d_avoid = 0.02;    ///< act below this free distance (m)
  double gain_turn = 3.0;   ///< rad/s of turn away at full proximity
};

struct Avoided {
  Twist u;
  bool active = false;  ///< true when a ray was below d_avoid
};

/// The safety layer (docs/method.md "Local avoidance"): when any ray is below d_avoid it
/// adds a turn away from the nearer side and scales the forward speed down with
/// the front rays' proximity, to 0 with 30 % of d_avoid still free (a robot
/// never drives into what it sees ahead, and stops short of touching it).
/// Otherwise desired passes unchanged. Runs before the wheel saturation.
Avoided avoid_collisions(const Twist& desired, const RayReadings& rays, const AvoidanceParams& p);

}  // namespace shoal
