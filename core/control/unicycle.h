#pragma once
#include "geometry/pose.h"

namespace shoal {

/// Exact integration of the unicycle over dt (s) with constant twist: an arc of
/// a circle when w != 0, a straight segment when w == 0 (|w dt| < 1e-9 is
/// treated as straight with the second-order correction). Never Euler.
Pose2 integrate_unicycle(const Pose2& p, const Twist& u, double dt);

}  // namespace shoal
