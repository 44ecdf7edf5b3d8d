#pragma once
#include "control/drive.h"
#include "geometry/pose.h"

namespace shoal {

/// A follower's slot behind its leader: separation l (m) from the leader's axle
/// to the follower's control point, and bearing psi (rad) from the leader's heading.
struct Slot {
  double l = 0, psi = 0;
  bool operator==(const Slot&) const = default;
};

struct SbcGains {
  double a1 = 1.0, a2 = 1.0;     ///< 1/s
  double d = 0.03;               ///< control point ahead of the axle (m), > 0
  double reverse_radius = 0.03;  ///< beyond this error a v<0 demand turns forward
};

/// The follower's control point P = p + d (cos theta, sin theta).
Vec2 control_point(const Pose2& p, double d);

/// Where the law wants the follower's control point: p_i + l (cos, sin)(theta_i + psi).
Vec2 slot_point(const Pose2& leader, const Slot& slot);

/// The raw SBC (l-psi) law (docs/method.md "Formation law"), non-singular form,
/// before any saturation. leader_u is the leader's current (v, w).
Twist sbc_law(const Pose2& leader, const Twist& leader_u, const Pose2& follower, const Slot& slot,
              const SbcGains& g);

/// The forward-turn rule for a law demanding v < 0 (docs/method.md "Formation law"): turn
/// forward on the tightest arc toward `demanded` (the point the law wants the control point at)
/// when it is more than reverse_radius away, else stop; then saturate().
Twist no_reverse(const Twist& law, const Pose2& follower, const Vec2& demanded, const SbcGains& g,
                 const DriveLimits& lim);

/// The follower's full command: the SBC law, then the forward-turn rule for a
/// v < 0 demand (tightest forward arc toward the demanded point when the control
/// point is more than reverse_radius from it, stop otherwise), then saturate().
Twist sbc_command(const Pose2& leader, const Twist& leader_u, const Pose2& follower,
                  const Slot& slot, const SbcGains& g, const DriveLimits& lim);

}  // namespace shoal
