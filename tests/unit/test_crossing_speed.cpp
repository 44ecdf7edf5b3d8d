// A troop released from yielding crosses behind the priority troop at its
// bypass speed (method/crossing_speed.h), and only then.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "formation/formation.h"
#include "method/bypass_lane.h"
#include "method/catch_up.h"
#include "method/crossing_speed.h"
#include "method/follower_room.h"

namespace shoal {
namespace {

constexpr double kCruise = 0.05;

// Troop 1, three robots cruising at 0.05 m/s toward (3, 0).
Scenario crossing_scenario() {
  Scenario s;
  s.catch_up = false;
  TroopSpec t;
  t.id = 1;
  t.robots = {1, 2, 3};
  t.start = {-2, 0, 0};
  t.target = {3, 0};
  t.cruise_speed = kCruise;
  s.troops = {t};
  return s;
}

// Troop 1 with its leader at `leader` and two followers behind it.
CrossingTroop n_at(const Vec2& leader) {
  return {{leader, leader + Vec2(-0.15, 0.1), leader + Vec2(-0.15, -0.1)}, leader, {3, 0}};
}

// Troop 2 of three robots round `centroid`, heading `theta` at 0.1 m/s.
GroupInfo p_at(const Vec2& centroid, double theta) {
  GroupInfo g;
  g.troop = 2;
  g.mode = TroopMode::maintenance;
  g.centroid = centroid;
  g.hull_radius = 0.1;
  const Vec2 h(std::cos(theta), std::sin(theta));
  const Vec2 side(-h.y(), h.x());
  const Vec2 front = centroid + 0.07 * h;
  g.leader_pose = {front.x(), front.y(), theta};
  g.leader_twist = {0.1, 0};
  g.cruise_speed = 0.1;
  g.target = centroid + 5 * h;
  const Vec2 rear = centroid - 0.07 * h;
  for (const Vec2& q : std::vector<Vec2>{front, rear + 0.1 * side, rear - 0.1 * side})
    g.hull.push_back({2, {q.x(), q.y(), theta}});
  return g;
}

double fast(const Scenario& s) {
  return kLobeSpeedShare * s.drive.v_max;
}

// With no room for its followers to close their errors: kLobeSpeedShare v_max.
double speed(const Scenario& s, const CrossingTroop& n, const GroupInfo& p, TroopId yielded_to,
             double room = 0) {
  return crossing_speed(s, n, {p}, yielded_to, kCruise, room);
}

TEST(CrossingSpeed, ATroopReleasedFromYieldingCrossesBehindPAtItsBypassSpeed) {
  const Scenario s = crossing_scenario();
  // P crosses N's line (x = 0, northward) and is 0.8 m past it; N's leader
  // stands 0.3 m short of P's line.
  const GroupInfo p = p_at({0, 0.8}, M_PI / 2);
  EXPECT_DOUBLE_EQ(speed(s, n_at({-0.3, 0}), p, 2), fast(s));
  // Half across P's corridor: still.
  EXPECT_DOUBLE_EQ(speed(s, n_at({0.2, 0}), p, 2), fast(s));
}

TEST(CrossingSpeed, OnlyBehindTheTroopItYieldedTo) {
  const Scenario s = crossing_scenario();
  const GroupInfo p = p_at({0, 0.8}, M_PI / 2);
  EXPECT_DOUBLE_EQ(speed(s, n_at({-0.3, 0}), p, 0), kCruise);  // it yielded to none
  EXPECT_DOUBLE_EQ(speed(s, n_at({-0.3, 0}), p, 3), kCruise);  // to a troop not in sight
}

TEST(CrossingSpeed, NotBeforePHasPassed) {
  const Scenario s = crossing_scenario();
  // P 0.8 m short of N's line, coming on.
  EXPECT_FALSE(crossing_behind(n_at({-0.3, 0}), p_at({0, -0.8}, M_PI / 2), 0.124));
  EXPECT_DOUBLE_EQ(speed(s, n_at({-0.3, 0}), p_at({0, -0.8}, M_PI / 2), 2), kCruise);
}

TEST(CrossingSpeed, NotFarShortOfPsCorridorNorOnceBeyondIt) {
  const Scenario s = crossing_scenario();
  const GroupInfo p = p_at({0, 0.8}, M_PI / 2);
  // Edge of the corridor: P's hull radius + clearance + kWaysMargin = 0.274 m.
  // 1.5 m short of P's line: it is in no one's way yet.
  EXPECT_DOUBLE_EQ(speed(s, n_at({-1.5, 0}), p, 2), kCruise);
  // Its last robots 0.3 m beyond the line: out of the corridor.
  EXPECT_TRUE(crossing_behind(n_at({0.4, 0}), p, 0.124));
  EXPECT_FALSE(crossing_behind(n_at({0.45, 0}), p, 0.124));
  EXPECT_DOUBLE_EQ(speed(s, n_at({0.45, 0}), p, 2), kCruise);
}

TEST(CrossingSpeed, NotAlongAWayThatFollowsPsLine) {
  // P heads 20 degrees off N's way: N behind it would close up on it.
  const double a = 20 * M_PI / 180;
  const GroupInfo p = p_at(Vec2(-0.3, 0) + 0.8 * Vec2(std::cos(a), std::sin(a)), a);
  EXPECT_FALSE(crossing_behind(n_at({-0.3, 0}), p, 0.124));
}

TEST(CrossingSpeed, NotWhereDrivingOnFasterWouldComeNearP) {
  const Scenario s = crossing_scenario();
  // P's centroid only 5 cm past N's line, its rear robots still short of it:
  // driving on at 0.8 v_max, N's leader would come within 0.13 m of one.
  const GroupInfo p = p_at({0, 0.05}, M_PI / 2);
  ASSERT_TRUE(crossing_behind(n_at({-0.3, 0}), p, 0.124));
  EXPECT_DOUBLE_EQ(speed(s, n_at({-0.3, 0}), p, 2), kCruise);
}

TEST(CrossingSpeed, FasterUpToVmaxAsFarAsItsFollowersHaveRoom) {
  const Scenario s = crossing_scenario();
  const GroupInfo p = p_at({0, 0.8}, M_PI / 2);
  const CrossingTroop n = n_at({-0.3, 0});
  EXPECT_DOUBLE_EQ(speed(s, n, p, 2, 1.0), s.drive.v_max);
  EXPECT_DOUBLE_EQ(speed(s, n, p, 2, 0.9), 0.9 * s.drive.v_max);
  EXPECT_DOUBLE_EQ(speed(s, n, p, 2, 0.5), fast(s));  // never below the share they keep up with
}

TEST(CrossingSpeed, TooNearPAtVmaxItCrossesAtTheSpeedItsFollowersKeepUpWith) {
  const Scenario s = crossing_scenario();
  const double sure = kLobeSpeedShare * s.drive.v_max;
  // P further and further past N's line: cruise (too near even at 0.8 v_max),
  // then 0.8 v_max (too near only at v_max), then v_max.
  double last = 0;
  int at_sure = 0;
  for (double y = 0.05; y <= 0.8; y += 0.01) {
    const double v = speed(s, n_at({-0.3, 0}), p_at({0, y}, M_PI / 2), 2, 1.0);
    EXPECT_TRUE(v == kCruise || v == sure || v == s.drive.v_max) << y << ": " << v;
    EXPECT_GE(v, last) << y;
    last = v;
    if (v == sure) ++at_sure;
  }
  EXPECT_GT(at_sure, 0);
  EXPECT_EQ(last, s.drive.v_max);
}

TEST(CrossingSpeed, TheLeaderDrivesItWithOrWithoutCatchingUpButNotInARisk) {
  Scenario s = crossing_scenario();
  s.troops.front().formation = make_formation("wedge", 2, 0.15, s.sbc.d);
  const TroopSpec& t = s.troops.front();
  const std::vector<GroupInfo> others = {p_at({0, 0.8}, M_PI / 2)};
  std::vector<RobotState> troop(3);
  const CrossingTroop n = n_at({-0.3, 0});
  for (std::size_t i = 0; i < troop.size(); ++i)
    troop[i].pose = {n.robots[i].x(), n.robots[i].y(), 0};
  LocalInfo plan;
  plan.mode = TroopMode::maintenance;
  // Its followers on their slots behind it: nothing holds it below v_max.
  const std::vector<Vec2> axles = formation_axles(t.formation, s.sbc.d);
  for (std::size_t i = 0; i < troop.size(); ++i) {
    const Vec2 q = n.leader + axles[i];
    troop[i].pose = {q.x(), q.y(), 0};
    troop[i].applied = {kCruise, 0};
  }
  ASSERT_DOUBLE_EQ(formation_room(s, axles, troop, 0, s.drive.v_max), 1.0);
  EXPECT_DOUBLE_EQ(route_speed(s, t, troop, 0, 0, plan, others, 2), s.drive.v_max);
  // One of them 2 cm behind its slot: it gives up the share that one lacks.
  troop[1].pose.x -= 0.02;
  const double room = formation_room(s, axles, troop, 0, s.drive.v_max);
  ASSERT_GT(room, kLobeSpeedShare);
  ASSERT_LT(room, 1.0);
  EXPECT_DOUBLE_EQ(route_speed(s, t, troop, 0, 0, plan, others, 2), room * s.drive.v_max);
  plan.risk = true;
  EXPECT_DOUBLE_EQ(route_speed(s, t, troop, 0, 0, plan, others, 2), kCruise);
  plan.risk = false;
  plan.mode = TroopMode::bifurcation;
  EXPECT_DOUBLE_EQ(route_speed(s, t, troop, 0, 0, plan, others, 2), kCruise);
}

}  // namespace
}  // namespace shoal
