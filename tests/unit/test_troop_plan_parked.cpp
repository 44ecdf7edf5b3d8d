// A troop meeting one that has parked (core/method/troop_plan): parking
// among it, the way past it, going round it, and its parked outline.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "epuck.h"
#include "method/risk.h"
#include "method/troop_plan.h"
#include "troop_plan_samples.h"

namespace shoal {
namespace {

using namespace test;

TEST(TroopPlan, ParksAmongAParkedTroopWhoseSpotItsTargetAdjoins) {
  const double clearance = 2 * kBodyRadius + 0.05;
  GroupInfo p = priority_troop_at({1.5, 0.0}, 0.0, 0.0);
  p.mode = TroopMode::arrived;
  GroupInfo n = non_priority_at({0.0, 0.3}, 0.0, 0.1);
  n.target = {1.55, 0.15};  // beside P's parked formation
  EXPECT_TRUE(parks_among(n, p, clearance));
  EXPECT_TRUE(parking_pair(n, p, clearance));
  EXPECT_TRUE(parking_pair(p, n, clearance));  // the same answer for both leaders
  EXPECT_FALSE(parks_among(p, n, clearance));
  // A target well away from P: N goes around P, if at all.
  n.target = {1.5, 1.0};
  EXPECT_FALSE(parking_pair(n, p, clearance));
  // P still moving: the ordinary method.
  n.target = {1.55, 0.15};
  p.mode = TroopMode::maintenance;
  EXPECT_FALSE(parking_pair(n, p, clearance));
  // Both arrived: nothing to do.
  p.mode = TroopMode::arrived;
  n.mode = TroopMode::arrived;
  EXPECT_FALSE(parking_pair(n, p, clearance));
}

TEST(TroopPlan, TheWayPastAParkedTroopIsJudgedAlongTheWayTheLeaderDrives) {
  const double r = kBodyRadius;
  GroupInfo p = priority_troop_at({1.0, 0.5}, 0.0, 0.0);
  p.mode = TroopMode::arrived;
  // N heads east along y = 0; P parked 0.5 m north of its line.
  GroupInfo n = non_priority_at({0.0, 0.0}, 0.0, 0.08);
  n.target = {2.5, 0.0};
  const Vec2 from = n.leader_pose.position();
  const double keep = 2 * r + 0.04;  // pass_keep
  EXPECT_TRUE(way_past_parked_clear(n, p, r));
  EXPECT_TRUE(way_along_clear_of(n, p, keep, {from, n.target}));
  // On a detour (planned round another troop) that swings north through
  // where P has parked since: blocked, though the straight way is clear.
  EXPECT_FALSE(way_along_clear_of(n, p, keep, {from, {1.0, 0.5}, n.target}));
  // One that swings south, away from P: clear.
  EXPECT_TRUE(way_along_clear_of(n, p, keep, {from, {1.0, -0.5}, n.target}));
  // Straight on past a P parked beside the way: N's northern robot drives
  // along y = 0.07, P's southern one stands at y0 - 0.07. Clear from
  // y0 - 0.14 = keep on, blocked just inside it.
  for (const double y0 : {keep + 0.145, keep + 0.135}) {
    GroupInfo beside = priority_troop_at({1.0, y0}, 0.0, 0.0);
    beside.mode = TroopMode::arrived;
    EXPECT_EQ(way_along_clear_of(n, beside, keep, {from, n.target}), y0 > keep + 0.14) << y0;
  }
}

TEST(TroopPlan, GoingRoundAParkedTroopClearsPastItAndHeadingOn) {
  const double r = kBodyRadius;
  const RiskParams rp{.clearance = 2 * r + 0.05};
  GroupInfo p = priority_troop_at({1.0, 0.0}, 0.0, 0.0);
  p.mode = TroopMode::arrived;
  // N has come round P's north side and is level with it, heading for its
  // target to the east: the way on is clear, but N still turns back towards
  // its line (0.3 rad off): not yet through.
  GroupInfo n = non_priority_at({1.0, 0.35}, 0.3, 0.08);
  n.target = {2.5, 0.35};
  ASSERT_TRUE(path_clear_of(n, p, 2 * r + 0.02));
  EXPECT_FALSE(heads_for_target(n));
  EXPECT_FALSE(decision_cleared(p, n, false, rp, r));
  // Headed along it: through.
  n = non_priority_at({1.0, 0.35}, 0.0, 0.08);
  n.target = {2.5, 0.35};
  EXPECT_TRUE(heads_for_target(n));
  EXPECT_TRUE(decision_cleared(p, n, false, rp, r));
  // Heading on, but P still stands on the way (the circles apart or not).
  n = non_priority_at({0.2, 0.0}, 0.0, 0.08);
  n.target = {2.5, 0.0};
  EXPECT_FALSE(decision_cleared(p, n, false, rp, r));
  // Near its target any heading will do.
  n = non_priority_at({2.4, 0.35}, 1.5, 0.02);
  n.target = {2.5, 0.35};
  EXPECT_TRUE(heads_for_target(n));
}

TEST(TroopPlan, ParkedOutlineKeepsTheHullAndFillsItsEdges) {
  GroupInfo p;
  for (const Vec2& c : {Vec2(0, 0), Vec2(0.3, 0), Vec2(0.3, 0.3), Vec2(0, 0.3)})
    p.hull.push_back({0, {c.x(), c.y(), 0}});
  const std::vector<Vec2> out = parked_outline(p, 0.04);
  // The four corners, and every edge point within half a step of one kept:
  // nothing can slip between two hull robots to the (unlisted) inner ones.
  for (const auto& h : p.hull)
    EXPECT_NE(std::find(out.begin(), out.end(), h.pose.position()), out.end());
  for (int e = 0; e < 4; ++e)
    for (double t = 0; t <= 1.0; t += 0.01) {
      const Vec2 a = p.hull[e].pose.position(), b = p.hull[(e + 1) % 4].pose.position();
      const Vec2 q = a + t * (b - a);
      double nearest = 1e9;
      for (const Vec2& c : out) nearest = std::min(nearest, (c - q).norm());
      EXPECT_LE(nearest, 0.02 + 1e-9) << "edge " << e << " at " << t;
    }
  EXPECT_EQ(out.size(), 4u * 8u);  // each 0.3 m edge in 8 pieces of kBodyRadius5 m
  // Two robots: their one edge, once.
  GroupInfo two;
  two.hull = {p.hull[0], p.hull[1]};
  EXPECT_EQ(parked_outline(two, 0.04).size(), 9u);  // both ends and 7 between
  // A lone robot: itself.
  GroupInfo one;
  one.hull.push_back({0, {1, 2, 0}});
  EXPECT_EQ(parked_outline(one, 0.05), (std::vector<Vec2>{Vec2(1, 2)}));
}

}  // namespace
}  // namespace shoal
