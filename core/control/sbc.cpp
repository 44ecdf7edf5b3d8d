#include "control/sbc.h"

#include <cmath>

#include "geometry/angle.h"

namespace shoal {

Vec2 control_point(const Pose2& p, double d) {
  return {p.x + d * std::cos(p.theta), p.y + d * std::sin(p.theta)};
}

Vec2 slot_point(const Pose2& leader, const Slot& slot) {
  const double a = leader.theta + slot.psi;
  return {leader.x + slot.l * std::cos(a), leader.y + slot.l * std::sin(a)};
}

Twist sbc_law(const Pose2& leader, const Twist& leader_u, const Pose2& follower, const Slot& slot,
              const SbcGains& g) {
  // The l-psi law (docs/method.md "Formation law"), non-singular form: with gamma = theta_i +
  // psi - theta_j, (A, B) are the demanded radial and tangential speeds of the control point in the
  // leader-to-follower frame, rotated into the follower's body frame: v_j = A cos gamma - B sin
  // gamma, d w_j = A sin gamma + B cos gamma.
  const Vec2 rel = control_point(follower, g.d) - leader.position();
  const double l = rel.norm();
  const double psi = wrap_pi(std::atan2(rel.y(), rel.x()) - leader.theta);
  const double gamma = leader.theta + psi - follower.theta;
  const double A = g.a1 * (slot.l - l) + leader_u.v * std::cos(psi);
  const double B = g.a2 * l * wrap_pi(slot.psi - psi) - leader_u.v * std::sin(psi) + l * leader_u.w;
  const double cg = std::cos(gamma), sg = std::sin(gamma);
  return {A * cg - B * sg, (A * sg + B * cg) / g.d};
}

Twist no_reverse(const Twist& law, const Pose2& follower, const Vec2& demanded, const SbcGains& g,
                 const DriveLimits& lim) {
  Twist u = law;
  if (u.v < 0) {
    const Vec2 err = demanded - control_point(follower, g.d);
    if (err.norm() > g.reverse_radius) {
      // Forward turn on the tightest arc toward the demanded point: the side is
      // the sign of its bearing from the follower's heading. A point dead
      // astern (bearing +-pi) takes the side the law itself turns to.
      const double bearing = wrap_pi(std::atan2(err.y(), err.x()) - follower.theta);
      double side = bearing >= 0 ? 1.0 : -1.0;
      if (std::abs(std::sin(bearing)) < 1e-9 && u.w != 0) side = u.w > 0 ? 1.0 : -1.0;
      u = {lim.v_min, side * lim.v_min / lim.half_axle};
    } else {
      u = {};  // close enough: stop rather than reverse
    }
  }
  return saturate(u, lim);
}

Twist sbc_command(const Pose2& leader, const Twist& leader_u, const Pose2& follower,
                  const Slot& slot, const SbcGains& g, const DriveLimits& lim) {
  return no_reverse(sbc_law(leader, leader_u, follower, slot, g), follower,
                    slot_point(leader, slot), g, lim);
}

}  // namespace shoal
