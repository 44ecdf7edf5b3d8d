// Unit tests of core/method/way_separation: two troops' hulls carried along
// straight ways in time; a troop that gives way goes on as soon as driving on
// keeps it clear of the priority troop all the way.
#include <gtest/gtest.h>

#include <cmath>

#include "method/risk.h"
#include "method/troop_plan.h"
#include "method/way_separation.h"

namespace shoal {
namespace {

constexpr double kR = 0.037;
constexpr double kClearance = 2 * kR + 0.05;

// A one-robot troop at `at`, heading `theta`, driving at `v` (cruise `cruise`)
// toward `target`.
GroupInfo troop(TroopId id, Vec2 at, double theta, double v, double cruise, Vec2 target) {
  GroupInfo g;
  g.troop = id;
  g.leader_pose = {at.x(), at.y(), theta};
  g.leader_twist = {v, 0};
  g.cruise_speed = cruise;
  g.target = target;
  g.centroid = at;
  g.hull.push_back({id, g.leader_pose});
  return g;
}

TEST(WaySeparation, IsTheClosestApproachOfStraightWays) {
  // P drives along +y through the origin at 0.1; N waits at (-0.5, 0) and
  // would drive along +x at 0.1. P at (0, -0.3): N reaches x = 0 at 5 s, P is
  // past the origin by 0.2 m then; the closest approach is earlier, along
  // the line joining them as they go.
  const GroupInfo p = troop(2, {0, -0.3}, M_PI / 2, 0.1, 0.1, {0, 5});
  const GroupInfo n = troop(1, {-0.5, 0}, 0, 0, 0.1, {5, 0});
  // Relative position (-0.5, 0.3), relative velocity (0.1, -0.1): closest
  // at t = 4 s, at (-0.1, -0.1).
  EXPECT_NEAR(predicted_separation(n, p, kWaysHorizon), std::hypot(0.1, 0.1), 1e-9);
}

TEST(WaySeparation, AYieldingTroopGoesOnOnceItReachesPsLineBehindP) {
  const GroupInfo n = troop(1, {-0.5, 0}, 0, 0, 0.1, {5, 0});
  // P still ahead of the crossing: N driving on now would meet it.
  EXPECT_FALSE(ways_part(n, troop(2, {0, -0.3}, M_PI / 2, 0.1, 0.1, {0, 5}), kClearance));
  // P just past the crossing (its only robot 0.1 m beyond N's line): the
  // circles of the risk test still overlap and P has not passed N's front
  // by the clearance, but by the time N gets to P's line P is 0.6 m on.
  const GroupInfo p = troop(2, {0, 0.1}, M_PI / 2, 0.1, 0.1, {0, 5});
  EXPECT_FALSE(priority_has_passed(p, n, kClearance));
  EXPECT_TRUE(ways_part(n, p, kClearance));
  // A P that stands for a tick is taken as coming on at its cruise speed.
  EXPECT_FALSE(ways_part(n, troop(2, {0, -0.3}, M_PI / 2, 0, 0.1, {0, 5}), kClearance));
}

TEST(WaySeparation, AFasterTroopBehindPGoesOnWhereItsRouteLeavesPs) {
  // P at 0.05 along +x; N 0.3 m behind it at 0.1, its route 15 degrees off.
  const double a = 15 * M_PI / 180;
  const Vec2 far(4 * std::cos(a), 4 * std::sin(a));
  const GroupInfo p = troop(2, {0.3, 0}, 0, 0.05, 0.05, {5, 0});
  // Still on P's line: driving on, it would run into P from behind.
  EXPECT_FALSE(ways_part(troop(1, {0, 0}, a, 0.05, 0.1, far), p, kClearance));
  // Its route already well off P's (N 0.3 m to the side): it pulls away.
  EXPECT_TRUE(ways_part(troop(1, {0, 0.3}, a, 0.05, 0.1, Vec2(0, 0.3) + far), p, kClearance));
}

TEST(WaySeparation, NeverForTroopsThatParkBesideEachOther) {
  // P has the way clear of N all the way, but the two targets lie 0.2 m apart.
  GroupInfo n = troop(1, {-0.5, 1}, 0, 0.1, 0.1, {2, 1.2});
  GroupInfo p = troop(2, {0, 0}, 0, 0.1, 0.1, {2, 1.0});
  n.hull_radius = p.hull_radius = 0.1;  // troops of a few robots
  EXPECT_GT(predicted_separation(n, p, kWaysHorizon), kClearance + kWaysMargin);
  EXPECT_FALSE(ways_part(n, p, kClearance));
}

TEST(WaySeparation, ClearsAYieldBeforePHasPassed) {
  const RiskParams rp{.clearance = kClearance};
  const GroupInfo n = troop(1, {-0.5, 0}, 0, 0, 0.1, {5, 0});
  EXPECT_FALSE(decision_cleared(troop(2, {0, -0.3}, M_PI / 2, 0.1, 0.1, {0, 5}), n, false, rp, kR));
  EXPECT_TRUE(decision_cleared(troop(2, {0, 0.1}, M_PI / 2, 0.1, 0.1, {0, 5}), n, false, rp, kR));
}

}  // namespace
}  // namespace shoal
