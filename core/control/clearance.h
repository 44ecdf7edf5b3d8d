#pragma once

namespace shoal {

/// Room (m) kept between the surfaces of two robots of different troops that
/// plan around each other: the clearance c = 2 r + 0.05 m of the method
/// (docs/method.md "Claims"). 5 cm, a little more than an e-puck's body radius
/// (0.037 m), absorbs what a plan does not model: followers lag and swing off
/// their slots as their leader turns or speeds up.
inline constexpr double kClearanceMargin = 0.05;

/// Centre-to-centre distance (m) two robots of this body radius keep: both
/// bodies plus kClearanceMargin between them.
constexpr double clearance(double body_radius) {
  return 2 * body_radius + kClearanceMargin;
}

}  // namespace shoal
