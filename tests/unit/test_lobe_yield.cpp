// Unit tests of core/method/lobe_yield: a lobe waiting at its apogee moves on
// out of the priority troop's way instead of standing in it.
#include <gtest/gtest.h>

#include <cmath>

#include "method/lobe_yield.h"

namespace shoal {
namespace {

// P: one robot at the origin heading along -x (as in paper-head-on).
GroupInfo p_heading_minus_x() {
  GroupInfo g;
  g.leader_pose = {0, 0, M_PI};
  g.hull.push_back({5, g.leader_pose});
  return g;
}

TEST(LobeYield, ARobotPHeadsAtHoldsItUp) {
  const DriveLimits d;
  // 0.15 m ahead, 2 cm off P's line: P would drive into it.
  EXPECT_TRUE(lobe_holds_up(p_heading_minus_x(), {{-0.15, -0.02, -1.3}}, d));
}

TEST(LobeYield, ARobotBesidePsWayOrBehindPOrFarAheadDoesNot) {
  const DriveLimits d;
  const double keep = 2 * d.body_radius + 0.02;
  const GroupInfo p = p_heading_minus_x();
  EXPECT_FALSE(lobe_holds_up(p, {{-0.10, -(keep + 0.005), -1.3}}, d));  // beside the way
  EXPECT_FALSE(lobe_holds_up(p, {{keep + 0.01, 0, 0}}, d));             // behind P
  const double ahead = kLobeLookahead * d.v_max;
  EXPECT_FALSE(lobe_holds_up(p, {{-(ahead + keep + 0.01), 0, 0}}, d));  // beyond the lookahead
  EXPECT_TRUE(lobe_holds_up(p, {{-(ahead + keep - 0.01), 0, 0}}, d));
}

TEST(LobeYield, AnyRobotOfTheLobeCountsAndAnyRobotOfPsHull) {
  const DriveLimits d;
  GroupInfo p = p_heading_minus_x();
  p.hull.push_back({6, {0.2, -0.3, M_PI}});  // a follower, on a lane of its own
  EXPECT_TRUE(lobe_holds_up(p, {{-0.5, 0.5, 0}, {0.05, -0.31, -1.3}}, d));
  EXPECT_FALSE(lobe_holds_up(p, {{-0.5, 0.5, 0}}, d));
}

TEST(LobeYield, ALobeInThePriorityTroopsCorridorAheadOfItIsInItsWay) {
  const DriveLimits d;
  const double keep = 2 * d.body_radius + 0.02;
  const double ahead = 2 * kLobeLookahead * d.v_max;
  const GroupInfo p = p_heading_minus_x();
  Corridor c;
  c.dir = {-1, 0};  // P's way, whatever its robots' headings
  // Beside the line of P's robot, within reach ahead: in the way, whichever
  // way the lobe's robot heads (lobe_holds_up asks P's robot to head at it).
  EXPECT_TRUE(lobe_in_corridor(p, c, {{-0.3, keep - 0.005, 0}}, d));
  EXPECT_FALSE(lobe_holds_up(p, {{-0.3, keep - 0.005, 0}}, d));
  EXPECT_FALSE(lobe_in_corridor(p, c, {{-0.3, keep + 0.005, 0}}, d));         // clear beside
  EXPECT_FALSE(lobe_in_corridor(p, c, {{keep + 0.01, 0, 0}}, d));             // behind P
  EXPECT_FALSE(lobe_in_corridor(p, c, {{-(ahead + keep + 0.01), 0, 0}}, d));  // far ahead
  // Along P's way, not its robot's heading: a robot of P turned 0.3 rad off it.
  GroupInfo turned = p;
  turned.hull[0].pose.theta = M_PI - 0.3;
  EXPECT_TRUE(lobe_in_corridor(turned, c, {{-0.3, 0.02, 0}}, d));
}

Bypass lobe_ending_down() {
  Bypass b;
  b.points = {{0, 0}, {0.1, -0.1}, {0.1, -0.2}};  // last leg heads -y: outward
  return b;
}

TEST(LobeYield, TheSpotIsPushedOnAlongThePathsLastDirectionUpToTheBound) {
  const Bypass b = lobe_ending_down();
  const Vec2 once = pushed_on(b, b.points.back(), 0.004, kMaxLobePush);
  EXPECT_NEAR(once.x(), 0.1, 1e-12);
  EXPECT_NEAR(once.y(), -0.204, 1e-12);
  const Vec2 twice = pushed_on(b, once, 0.004, kMaxLobePush);
  EXPECT_NEAR(twice.y(), -0.208, 1e-12);
  const Vec2 capped = pushed_on(b, {0.1, -0.2 - kMaxLobePush + 0.001}, 0.004, kMaxLobePush);
  EXPECT_NEAR(capped.y(), -0.2 - kMaxLobePush, 1e-12);
}

TEST(LobeYield, TheWayEndsAtTheSpotOrAtTheApogee) {
  const Bypass b = lobe_ending_down();
  EXPECT_EQ(lobe_way(b, b.points.back()).points().size(), 3u);
  const Polyline on = lobe_way(b, {0.1, -0.3});
  ASSERT_EQ(on.points().size(), 4u);
  EXPECT_NEAR(on.length(), b.length() + 0.1, 1e-12);
}

}  // namespace
}  // namespace shoal
