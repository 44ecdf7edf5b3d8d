// The speed laws of core/method/troop_plan: a synchronised sub-leader's, a
// yielding troop's cap and a following troop's (docs/method.md "Other
// sectors").
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/angle.h"
#include "method/troop_plan.h"
#include "troop_plan_samples.h"

namespace shoal {
namespace {

using namespace test;

// ---------------------------------------------------------------- speed laws

TEST(TroopPlan, SynchronisedSpeedIsArcOverTimeLeftClamped) {
  const Scenario s = head_on();
  Corridor c;
  c.dir = {1, 0};
  c.speed = 0.1;
  c.front = 0.0;
  const Vec2 apogee(1.0, 0.3);  // 1 m ahead of P's front: 10 s left
  const double ceiling = 0.1;
  EXPECT_NEAR(synchronised_speed(0.4, ceiling, c, apogee, 0.02), 0.04, 1e-12);
  // Too little arc: the floor.
  EXPECT_DOUBLE_EQ(synchronised_speed(0.05, ceiling, c, apogee, 0.02), 0.02);
  // Too much arc: the ceiling.
  EXPECT_DOUBLE_EQ(synchronised_speed(2.0, ceiling, c, apogee, 0.02), ceiling);
  // A floor above the ceiling never lifts the speed above the ceiling.
  EXPECT_DOUBLE_EQ(synchronised_speed(0.05, ceiling, c, apogee, 0.5), ceiling);
  // P already at or past the apogee's station, or standing still: full (ceiling) speed.
  Corridor past = c;
  past.front = 1.0;
  EXPECT_DOUBLE_EQ(synchronised_speed(0.4, ceiling, past, apogee, 0.02), ceiling);
  Corridor still = c;
  still.speed = 0;
  EXPECT_DOUBLE_EQ(synchronised_speed(0.4, ceiling, still, apogee, 0.02), ceiling);
}

TEST(TroopPlan, YieldSpeedCapFallsToZeroApproachingTheCorridor) {
  const Scenario s = head_on();
  const TroopSpec& t = *s.troop(1);
  const double r = s.drive.body_radius, clearance = 2 * r + 0.05;
  // P moves east along y = 0; N comes from the north heading south (alpha = 3 pi / 2).
  const GroupInfo p = priority_troop_at({0.0, 0.0}, 0.0, 0.1);
  const Corridor c = corridor_of(p, r);
  const double edge = c.half_width + r + clearance;  // where the nearest robot must stop
  double previous = t.cruise_speed;
  bool saw_cruise = false;
  for (double y = 1.2; y > edge + 1e-4; y -= 0.01) {
    // The troop's nearest robot is its front one, at y.
    const double cap = yield_speed_cap(s, t, column_at(0.3, y, -kPi / 2), p, clearance);
    ASSERT_GE(cap, 0) << "y " << y;
    EXPECT_LE(cap, previous + 1e-12) << "y " << y;
    EXPECT_NEAR(cap, std::min(t.cruise_speed, s.method.final_gain * (y - edge)), 1e-9);
    saw_cruise = saw_cruise || cap == t.cruise_speed;
    previous = cap;
  }
  EXPECT_TRUE(saw_cruise);
  EXPECT_LT(previous, 1e-3);
  EXPECT_LT(yield_speed_cap(s, t, column_at(0.3, edge + 1e-4, -kPi / 2), p, clearance), 1e-4);
  // An oblique approach: the distance to travel is the lateral gap over the closing rate.
  const double th = -kPi / 2 + 0.5;
  const double cap = yield_speed_cap(s, t, column_at(0.3, edge + 0.05, th), p, clearance);
  EXPECT_NEAR(cap, s.method.final_gain * 0.05 / std::abs(std::sin(th)), 1e-9);
  // From the south, heading north, the mirror.
  EXPECT_NEAR(yield_speed_cap(s, t, column_at(0.3, -edge - 0.05, kPi / 2), p, clearance),
              s.method.final_gain * 0.05, 1e-9);
  // Moving away, or along P's line: no cap.
  EXPECT_EQ(yield_speed_cap(s, t, column_at(0.3, 0.6, kPi / 2), p, clearance), -1);
  EXPECT_EQ(yield_speed_cap(s, t, column_at(0.3, 0.6, 0.0), p, clearance), -1);
  EXPECT_EQ(yield_speed_cap(s, t, column_at(0.3, -0.6, -kPi / 2), p, clearance), -1);
}

TEST(TroopPlan, FollowSpeedCapKeepsTheCirclesApart) {
  const Scenario s = head_on();
  const TroopSpec& t = *s.troop(1);  // cruise 0.08
  const RiskParams rp;
  GroupInfo p = priority_troop_at({1.0, 0.0}, 0.0, 0.05);  // P ahead, slower than N
  GroupInfo self = priority_troop_at({0.0, 0.0}, 0.0, 0.08);
  self.troop = 1;
  const double needed = p.hull_radius + self.hull_radius + 2 * rp.r_g;
  auto at_gap = [&](double gap) {
    GroupInfo n = self;
    n.centroid = p.centroid - Vec2(gap, 0);
    return follow_speed_cap(s, t, n, p, rp);
  };
  // Exactly at the gap: P's speed.
  EXPECT_NEAR(at_gap(needed), 0.05, 1e-12);
  // Farther: faster (up to cruise); nearer: slower (down to 0).
  EXPECT_NEAR(at_gap(needed + 0.02), 0.05 + s.method.final_gain * 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(at_gap(needed + 1.0), t.cruise_speed);
  EXPECT_NEAR(at_gap(needed - 0.04), 0.05 - s.method.final_gain * 0.04, 1e-12);
  EXPECT_DOUBLE_EQ(at_gap(needed - 0.5), 0.0);
  // P standing still: half the clearance each as margin instead of R_g.
  p.leader_twist.v = 0;
  const double still = p.hull_radius + self.hull_radius + rp.clearance;
  EXPECT_NEAR(at_gap(still), 0.0, 1e-12);
  EXPECT_NEAR(at_gap(still + 0.1), s.method.final_gain * 0.1, 1e-12);
}

}  // namespace
}  // namespace shoal
