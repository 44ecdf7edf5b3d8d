// Unit tests of core/control/sbc: the SBC formation law's control and slot
// points, its error dynamics, and followers converging to their slots
// (docs/method.md "The laws").
#include <gtest/gtest.h>

#include <cmath>

#include "control/drive.h"
#include "control/sbc.h"
#include "control/unicycle.h"
#include "geometry/angle.h"

namespace shoal {
namespace {

constexpr double kDeg = kPi / 180.0;

// ----------------------------------------------------------------- SBC

// l and psi of the formation law (docs/method.md "Formation law"): from the leader's axle to the
// follower's control point, bearing from the leader's heading.
Slot measure(const Pose2& leader, const Pose2& follower, double d) {
  const Vec2 r = control_point(follower, d) - leader.position();
  return {r.norm(), wrap_pi(std::atan2(r.y(), r.x()) - leader.theta)};
}

TEST(Sbc, ControlPointAndSlotPoint) {
  const Pose2 f{1, 2, kPi / 2};
  EXPECT_NEAR((control_point(f, 0.03) - Vec2(1, 2.03)).norm(), 0, 1e-15);
  const Pose2 l{0, 0, kPi / 2};
  EXPECT_NEAR((slot_point(l, {0.1, kPi / 2}) - Vec2(-0.1, 0)).norm(), 0, 1e-15);
}

TEST(Sbc, LawGivesExactFirstOrderErrorDynamics) {
  // Before saturation the law makes l_dot = a1 (l_d - l) and
  // psi_dot = a2 (psi_d - psi): check by finite differences of one tiny step.
  SbcGains g;
  g.a1 = 1.3;
  g.a2 = 0.7;
  const Pose2 leader{0.1, -0.2, 0.4};
  const Twist lu{0.08, 0.16};
  const Pose2 follower{-0.05, 0.0, 0.9};
  const Slot slot{0.15, 2.5};
  const Twist u = sbc_law(leader, lu, follower, slot, g);
  const double h = 1e-6;
  const Slot m0 = measure(leader, follower, g.d);
  const Slot m1 =
      measure(integrate_unicycle(leader, lu, h), integrate_unicycle(follower, u, h), g.d);
  EXPECT_NEAR((m1.l - m0.l) / h, g.a1 * (slot.l - m0.l), 1e-6);
  EXPECT_NEAR(wrap_pi(m1.psi - m0.psi) / h, g.a2 * wrap_pi(slot.psi - m0.psi), 1e-5);
}

TEST(Sbc, LawMatchesClassicFormAwayFromSingularity) {
  const SbcGains g;
  const Pose2 leader{0, 0, 0.2};
  const Twist lu{0.07, 0.1};
  const Pose2 follower{-0.12, 0.07, 0.5};
  const Slot slot{0.15, 2.5};
  const Twist u = sbc_law(leader, lu, follower, slot, g);
  const Slot m = measure(leader, follower, g.d);
  const double gamma = leader.theta + m.psi - follower.theta;
  const double A = g.a1 * (slot.l - m.l) + lu.v * std::cos(m.psi);
  const double B = g.a2 * m.l * wrap_pi(slot.psi - m.psi) - lu.v * std::sin(m.psi) + m.l * lu.w;
  ASSERT_GT(std::abs(std::cos(gamma)), 0.1);
  const double rho = A / std::cos(gamma);
  const double w = std::cos(gamma) / g.d * (B + rho * std::sin(gamma));
  const double v = rho - g.d * w * std::tan(gamma);
  EXPECT_NEAR(u.v, v, 1e-12);
  EXPECT_NEAR(u.w, w, 1e-10);
}

TEST(Sbc, FollowerConvergesToSlotBehindCirclingLeader) {
  const SbcGains g;
  const DriveLimits lim;
  const Slot slot{0.15, 2.5};
  const double dt = 0.05;
  const Twist lu{0.08, 0.16};  // circle of radius 0.5 m
  Pose2 leader{0, 0, 0};
  // Start 5 cm off the slot: the control point displaced along the leader's
  // -y and +x, heading like the leader.
  const Vec2 target = slot_point(leader, slot) + Vec2(0.03, -0.04);
  Pose2 follower{target.x() - g.d, target.y(), 0.0};
  ASSERT_NEAR((control_point(follower, g.d) - slot_point(leader, slot)).norm(), 0.05, 1e-12);
  for (int k = 0; k < static_cast<int>(20.0 / dt); ++k) {
    const Twist u = sbc_command(leader, lu, follower, slot, g, lim);
    ASSERT_TRUE(std::isfinite(u.v) && std::isfinite(u.w));
    ASSERT_GE(u.v, 0);  // a follower never reverses
    follower = integrate_unicycle(follower, u, dt);
    leader = integrate_unicycle(leader, lu, dt);
  }
  const Slot m = measure(leader, follower, g.d);
  EXPECT_LT(std::abs(m.l - slot.l), 0.005);
  EXPECT_LT(std::abs(wrap_pi(m.psi - slot.psi)), 1.0 * kDeg);
}

TEST(Sbc, FollowerConvergesBehindStraightLeaderFromFarther) {
  const SbcGains g;
  const DriveLimits lim;
  const Slot slot{0.12, -2.6};
  const double dt = 0.05;
  const Twist lu{0.06, 0.0};
  Pose2 leader{0, 0, 0.3};
  Pose2 follower{-0.25, -0.15, 0.3};
  for (int k = 0; k < 600; ++k) {
    const Twist u = sbc_command(leader, lu, follower, slot, g, lim);
    follower = integrate_unicycle(follower, u, dt);
    leader = integrate_unicycle(leader, lu, dt);
  }
  const Slot m = measure(leader, follower, g.d);
  EXPECT_LT(std::abs(m.l - slot.l), 0.005);
  EXPECT_LT(std::abs(wrap_pi(m.psi - slot.psi)), 1.0 * kDeg);
}

TEST(Sbc, ReverseDemandTurnsForwardOnTightestArc) {
  const SbcGains g;
  const DriveLimits lim;
  const Pose2 leader{0, 0, 0};
  const Twist lu{0.0, 0.0};
  const Slot slot{0.15, kPi};  // straight behind the leader
  // Follower well ahead of its slot (control point 0.10 m in front of it),
  // facing the leader's way: the law demands v < 0.
  const Vec2 sp = slot_point(leader, slot);
  Pose2 ahead{sp.x() + 0.10 - g.d, sp.y() + 0.01, 0.0};
  ASSERT_LT(sbc_law(leader, lu, ahead, slot, g).v, 0);
  const Twist u = sbc_command(leader, lu, ahead, slot, g, lim);
  EXPECT_NEAR(u.v, lim.v_min, 1e-15);
  EXPECT_NEAR(std::abs(u.w), lim.v_min / lim.half_axle, 1e-12);
  // The slot is behind and to the right (its y is below): it turns right.
  EXPECT_LT(u.w, 0);
  // Mirror: slot behind and to the left -> turns left.
  Pose2 ahead_right{sp.x() + 0.10 - g.d, sp.y() - 0.01, 0.0};
  ASSERT_LT(sbc_law(leader, lu, ahead_right, slot, g).v, 0);
  EXPECT_GT(sbc_command(leader, lu, ahead_right, slot, g, lim).w, 0);
  // Within reverse_radius of the slot, a v < 0 demand stops the robot.
  Pose2 near{sp.x() + 0.02 - g.d, sp.y(), 0.0};
  ASSERT_LT(sbc_law(leader, lu, near, slot, g).v, 0);
  EXPECT_EQ(sbc_command(leader, lu, near, slot, g, lim), (Twist{0, 0}));
}

TEST(Sbc, ForwardTurnEventuallyReachesSlot) {
  // A follower placed ahead of its slot loops round on forward arcs and then
  // settles, without ever reversing.
  const SbcGains g;
  const DriveLimits lim;
  const Slot slot{0.15, kPi};
  Pose2 leader{0, 0, 0};
  const Twist lu{0.03, 0.0};
  Pose2 follower{0.1, 0.02, 0.0};
  for (int k = 0; k < 1200; ++k) {
    const Twist u = sbc_command(leader, lu, follower, slot, g, lim);
    ASSERT_GE(u.v, 0);
    follower = integrate_unicycle(follower, u, 0.05);
    leader = integrate_unicycle(leader, lu, 0.05);
  }
  const Slot m = measure(leader, follower, g.d);
  EXPECT_LT(std::abs(m.l - slot.l), 0.005);
  EXPECT_LT(std::abs(wrap_pi(m.psi - slot.psi)), 2.0 * kDeg);
}

}  // namespace
}  // namespace shoal
