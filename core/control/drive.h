#pragma once
#include "geometry/pose.h"

namespace shoal {

/// Differential-drive limits (e-puck defaults, SI units).
struct DriveLimits {
  double body_radius = 0.037;      ///< m
  double half_axle = 0.0265;       ///< b (m): wheel base is 2b
  double wheel_speed_max = 0.129;  ///< m/s per wheel
  double v_max = 0.129;            ///< m/s forward
  double v_min = 0.02;             ///< m/s: slowest speed of a moving robot
};

struct WheelSpeeds {
  double left = 0, right = 0;  ///< m/s
};

/// v_L = v - b w, v_R = v + b w.
WheelSpeeds to_wheels(const Twist& u, double half_axle);
Twist from_wheels(const WheelSpeeds& s, double half_axle);

/// Curvature-preserving saturation (docs/method.md "Drive limits"): cap |kappa| at
/// 1/b (the only step that changes kappa), stop when v < 0, then scale v and w
/// by one common factor so that both wheels and v respect their limits.
Twist saturate(const Twist& desired, const DriveLimits& lim);

/// The common factor saturate() scales a demand by (1 when both wheels and v
/// are within their limits, less when they are not): how much of what its law
/// asks a robot can drive. A demand to reverse or stop counts 1: it asks for
/// no speed (a robot ahead of where its law wants it, or one facing away from
/// it, which turns forward toward it: no_reverse).
double drive_share(const Twist& desired, const DriveLimits& lim);

/// The paper's speed ceiling on a path of curvature kappa:
/// V_m = wheel_speed_max / (1 + b |kappa|).
double speed_ceiling(double kappa, const DriveLimits& lim);

}  // namespace shoal
