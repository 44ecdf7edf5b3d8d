// A leader drives faster than kLobeSpeedShare v_max only as far as its
// followers' laws have room (method/follower_room.h; drive_share in
// control/drive.h).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/drive.h"
#include "method/follower_room.h"

namespace shoal {
namespace {

TEST(DriveShare, IsOneWithinTheLimitsAndSaturatesFactorBeyondThem) {
  const DriveLimits d;
  EXPECT_DOUBLE_EQ(drive_share({0.1, 0}, d), 1.0);
  EXPECT_DOUBLE_EQ(drive_share({2 * d.v_max, 0}, d), 0.5);
  // Turning, the outer wheel drives v + b w.
  const Twist turn{0.12, 1.0};
  EXPECT_NEAR(drive_share(turn, d), d.wheel_speed_max / (0.12 + d.half_axle), 1e-12);
  EXPECT_NEAR(saturate(turn, d).v, turn.v * drive_share(turn, d), 1e-12);
  // Ahead of where its law wants it, a robot needs no speed.
  EXPECT_DOUBLE_EQ(drive_share({-0.2, 0}, d), 1.0);
}

// A leader at the origin heading +x (at 0.05 m/s), and one follower `lag` m
// behind the slot 0.15 m behind it.
std::vector<RobotState> leader_and_follower(double lag) {
  std::vector<RobotState> troop(2);
  troop[0].id = 1;
  troop[0].applied = {0.05, 0};
  troop[1].id = 2;
  troop[1].pose = {-0.15 - lag, 0, 0};
  return troop;
}

const std::vector<Vec2> kColumn = {{0, 0}, {-0.15, 0}};

TEST(FormationRoom, FollowersOnTheirSlotsLeaveTheLeaderItsTopSpeed) {
  const Scenario s;
  EXPECT_DOUBLE_EQ(formation_room(s, kColumn, leader_and_follower(0), 0, s.drive.v_max), 1.0);
}

TEST(FormationRoom, ALaggingFollowerTakesTheShareItLacks) {
  const Scenario s;
  const double v = s.drive.v_max;
  // Behind a leader at v_max its law would ask v_max plus a1 times its lag,
  // whatever the leader drove at last.
  const double room = formation_room(s, kColumn, leader_and_follower(0.05), 0, v);
  EXPECT_NEAR(room, v / (v + s.sbc.a1 * 0.05), 1e-9);
  // A slower top leaves it room to close the same lag.
  EXPECT_DOUBLE_EQ(formation_room(s, kColumn, leader_and_follower(0.05), 0, 0.06), 1.0);
  // Lost or arrived, a follower asks nothing.
  auto troop = leader_and_follower(0.05);
  troop[1].lost = true;
  EXPECT_DOUBLE_EQ(formation_room(s, kColumn, troop, 0, v), 1.0);
  troop[1].lost = false;
  troop[1].arrived = true;
  EXPECT_DOUBLE_EQ(formation_room(s, kColumn, troop, 0, v), 1.0);
}

TEST(FlockRoom, OnlyTheSubLeadersOwnFlockCounts) {
  Scenario s;
  TroopSpec t;
  t.robots = {1, 2};
  const double v = s.drive.v_max;
  LocalInfo plan;
  plan.forward = {1, 0};
  Assignment a;
  a.robot = 2;
  a.role = Role::flock;
  a.ref = 1;
  a.l_d = 0.15;  // from the sub-leader's axle to the follower's control point
  a.psi_d = M_PI;
  plan.assignments = {a};
  auto troop = leader_and_follower(0);
  troop[1].pose.x = -0.15 - s.sbc.d;  // its control point on its place
  EXPECT_DOUBLE_EQ(flock_room(s, t, troop, 0, plan, v), 1.0);
  troop[1].pose.x -= 0.05;
  EXPECT_NEAR(flock_room(s, t, troop, 0, plan, v), v / (v + s.sbc.a1 * 0.05), 1e-9);
  // Flocking behind another robot, it is not this sub-leader's to wait for.
  plan.assignments[0].ref = 3;
  EXPECT_DOUBLE_EQ(flock_room(s, t, troop, 0, plan, v), 1.0);
}

TEST(RoomySpeed, TopScaledByTheRoomButNeverBelowTheSureSpeed) {
  EXPECT_DOUBLE_EQ(roomy_speed(0.1, 0.129, 1.0), 0.129);
  EXPECT_DOUBLE_EQ(roomy_speed(0.1, 0.129, 0.9), 0.9 * 0.129);
  EXPECT_DOUBLE_EQ(roomy_speed(0.1, 0.129, 0.5), 0.1);
  EXPECT_DOUBLE_EQ(roomy_speed(0.1, 0.07, 1.0), 0.07);  // the curve allows no more
}

}  // namespace
}  // namespace shoal
