// How a non-priority troop resolves a meeting (core/method/troop_plan): by
// sector and place, whether it can stop short or clear ahead, and whether a
// way crosses P's corridor.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>

#include "control/drive.h"
#include "epuck.h"
#include "geometry/angle.h"
#include "method/troop_plan.h"
#include "troop_plan_samples.h"

namespace shoal {
namespace {

using namespace test;

TEST(TroopPlan, CanStopShortOnlyWhileTheWholeHullIsOutsideTheCorridorsEdge) {
  const double r = kBodyRadius, clearance = 2 * r + 0.05;
  // P moves east along y = 0; N comes from the south heading north.
  const GroupInfo p = priority_troop_at({0.0, 0.0}, 0.0, 0.1);
  const Corridor c = corridor_of(p, r);
  const double edge = c.half_width + r + clearance;
  const GroupInfo far = non_priority_at({0.0, -0.8}, kPi / 2, 0.05);
  EXPECT_TRUE(can_stop_short(far, p, r, clearance));
  double front = -1e9;
  for (const auto& h : far.hull) front = std::max(front, h.pose.y);
  const double lead = front + 0.8;  // how far the nearest (front) robot is ahead of `centre`
  EXPECT_TRUE(
      can_stop_short(non_priority_at({0.0, -edge - lead - 0.01}, kPi / 2, 0.05), p, r, clearance));
  EXPECT_FALSE(
      can_stop_short(non_priority_at({0.0, -edge - lead + 0.01}, kPi / 2, 0.05), p, r, clearance));
  // Inside the corridor already, from either side.
  EXPECT_FALSE(can_stop_short(non_priority_at({0.0, -0.1}, kPi / 2, 0.05), p, r, clearance));
  EXPECT_FALSE(can_stop_short(non_priority_at({0.0, 0.1}, -kPi / 2, 0.05), p, r, clearance));
  // Moving away from P's line, or along it: nothing to stop for.
  EXPECT_TRUE(can_stop_short(non_priority_at({0.0, -0.1}, -kPi / 2, 0.05), p, r, clearance));
  EXPECT_TRUE(can_stop_short(non_priority_at({0.5, -0.1}, kPi, 0.05), p, r, clearance));
}

TEST(TroopPlan, ResolutionBySectorAndPlace) {
  const double r = kBodyRadius, clearance = 2 * r + 0.05;
  const GroupInfo p = priority_troop_at({0.0, 0.0}, 0.0, 0.1);
  const auto res = [&](Vec2 at, double theta) {
    const GroupInfo n = non_priority_at(at, theta, 0.08);
    return resolution_of(p, n, meeting_angle(p, n), r, clearance);
  };
  // Crossing: yield, even from inside the corridor (the priority rule keeps
  // such a troop from being N when the other can stop instead).
  EXPECT_EQ(res({1.0, -0.8}, kPi / 2), Resolution::yield);
  EXPECT_EQ(res({1.0, -0.1}, kPi / 2), Resolution::yield);
  // Frontal: bypass.
  EXPECT_EQ(res({1.5, 0.05}, kPi), Resolution::bypass);
  EXPECT_EQ(res({1.5, 0.5}, kPi + 0.6), Resolution::bypass);
  // Same direction, converging from outside the corridor: yield (stop short).
  EXPECT_EQ(res({0.5, -0.9}, kPi / 4), Resolution::yield);
  EXPECT_EQ(res({-0.5, 0.9}, -kPi / 4), Resolution::yield);
  // Same direction inside the corridor, or not closing on P's line: behind P
  // follows, ahead of P bypasses.
  EXPECT_EQ(res({-0.6, 0.02}, 0.1), Resolution::follow);
  EXPECT_EQ(res({-0.6, 0.02}, -0.1), Resolution::follow);
  EXPECT_EQ(res({-0.6, -0.5}, -0.3), Resolution::follow);
  EXPECT_EQ(res({0.6, 0.02}, 0.1), Resolution::bypass);
  // An arrived P is never waited for nor followed: it is gone round.
  GroupInfo arrived = priority_troop_at({0.0, 0.0}, 0.0, 0.0);
  arrived.mode = TroopMode::arrived;
  for (const auto& [at, theta] : {std::pair{Vec2(1.0, -0.8), kPi / 2}, {Vec2(-0.6, 0.02), 0.1}}) {
    const GroupInfo n = non_priority_at(at, theta, 0.08);
    EXPECT_EQ(resolution_of(arrived, n, meeting_angle(arrived, n), r, clearance),
              Resolution::bypass);
  }
}

TEST(TroopPlan, CanClearAheadCountsASplitsHalvesAndALobesWholeHull) {
  const double r = kBodyRadius, clearance = 2 * r + 0.05;
  DriveLimits drive;
  drive.body_radius = r;
  // P moves east along y = 0 at 0.1 m/s; N ahead at 0.05 m/s, same heading.
  const GroupInfo p = priority_troop_at({0.0, 0.0}, 0.0, 0.1);
  // N: two robots side by side, 0.2 m apart across P's line, centred at y.
  const auto clears = [&](double y, double behind_gap) {
    const Corridor c = corridor_of(p, r);
    const double x = c.front + r + behind_gap;
    GroupInfo n = non_priority_at({x, y}, 0.0, 0.05);
    n.hull = {{1, {x, y + 0.1, 0.0}}, {2, {x, y - 0.1, 0.0}}};
    n.leader_pose = n.hull.front().pose;
    n.centroid = {x, y};
    n.hull_radius = 0.1;
    return can_clear_ahead(n, p, 0.0, drive, clearance);
  };
  // Straddling P's line (a split): each robot clears to its own side, 0.1 m
  // nearer the edge than the line. On one side only (one lobe, here 0.11 m
  // right of the line): the robot nearer the line has to cross the rest, 0.01 m
  // short of the edge's distance from the line.
  double split_needed = 0, lobe_needed = 0;
  for (double gap = 0.01; gap < 5.0; gap += 0.01) {
    if (!split_needed && clears(0.0, gap)) split_needed = gap;
    if (!lobe_needed && clears(-0.11, gap)) lobe_needed = gap;
  }
  ASSERT_GT(split_needed, 0);
  ASSERT_GT(lobe_needed, 0);
  // Escape distances need - 0.1 and need - 0.01; the time before contact is
  // proportional to the gap, so the gaps needed are in the same ratio.
  const double need = corridor_of(p, r).half_width + r + clearance;
  EXPECT_NEAR(lobe_needed / split_needed, (need - 0.01) / (need - 0.1), 0.06);
  // Far enough ahead anything clears; touching, nothing does.
  EXPECT_TRUE(clears(-0.11, 5.0));
  EXPECT_FALSE(clears(-0.11, 0.0));
  // Clear of the corridor already.
  EXPECT_TRUE(can_clear_ahead(non_priority_at({0.3, -1.0}, 0.0, 0.05), p, 0.0, drive, clearance));
}

TEST(TroopPlan, AWayCrossesACorridorOnlyAheadOfItsTroopsRear) {
  const double r = kBodyRadius, keep = r + 0.124;
  // P heads east along y = 0 from x = 0.
  const Corridor c = corridor_of(priority_troop_at({0.0, 0.0}, 0.0, 0.1), r);
  // From the north side to the south, ahead of P: across it.
  EXPECT_TRUE(way_crosses_corridor({1.0, 0.6}, {1.0, -0.6}, c, keep));
  // The same well behind P's rear: it has passed there.
  EXPECT_FALSE(way_crosses_corridor({-1.0, 0.6}, {-1.0, -0.6}, c, keep));
  // Along it, outside its width plus keep: clear.
  const double edge = c.half_width + keep;
  EXPECT_FALSE(way_crosses_corridor({0.5, edge + 0.01}, {2.0, edge + 0.01}, c, keep));
  EXPECT_TRUE(way_crosses_corridor({0.5, edge + 0.01}, {2.0, edge - 0.01}, c, keep));
}

}  // namespace
}  // namespace shoal
