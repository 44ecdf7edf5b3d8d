// Unit tests of core/method/lobe_succession: a lobe whose sub-leader is lost
// goes on behind the next of its robots, on the lost one's path moved by
// where that robot stands, and a lobe is placed against the way of a troop
// led by a successor, not against that successor's heading.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "control/flocking.h"
#include "method/lobe_succession.h"
#include "method/motion.h"
#include "method/troop_brain.h"
#include "scenario/scenario_loader.h"
#include "shipped_scenario.h"

namespace shoal {
namespace {

Scenario oblique() {
  return test::shipped_scenario("paper-oblique");
}

RobotState at(RobotId id, double x, double y, bool lost = false) {
  RobotState st;
  st.id = id;
  st.troop = 1;
  st.pose = {x, y, -M_PI / 2};
  st.lost = lost;
  return st;
}

// One lobe of troop 1 (robots 1-4), heading -x: 1 leads it on its Lorenz
// path; 2, 3, 4 flock behind it.
LocalInfo one_lobe() {
  LocalInfo p;
  p.troop = 1;
  p.mode = TroopMode::bifurcation;
  p.forward = {-1, 0};
  p.split_tick = 100;
  SubLeaderPlan sp;
  sp.robot = 1;
  sp.origin = {0.5, 0.5};
  sp.apogee = {0.2, 0.9};
  p.subleaders.push_back(sp);
  Assignment lead;
  lead.robot = 1;
  lead.role = Role::bypass;
  p.assignments.push_back(lead);
  for (RobotId id : {2, 3, 4}) {
    Assignment a;
    a.robot = id;
    a.role = Role::flock;
    a.ref = 1;
    a.l_d = 0.12;
    p.assignments.push_back(a);
  }
  return p;
}

TEST(LobeSuccession, ALostSubLeadersLobeIsHandedToItsFrontMostRobot) {
  const Scenario s = oblique();
  LocalInfo p = one_lobe();
  // 1 lost at (0.3, 0.7); 3 is the front-most of the others along -x.
  const std::vector<RobotState> troop = {at(1, 0.3, 0.7, true), at(2, 0.45, 0.62), at(3, 0.38, 0.8),
                                         at(4, 0.5, 0.75)};
  ASSERT_TRUE(hand_over_lost_subleaders(p, troop, s));
  ASSERT_EQ(p.subleaders.size(), 1u);
  const SubLeaderPlan& sp = p.subleaders.front();
  EXPECT_EQ(sp.robot, 3u);
  // The path and its waiting spot move with the lobe: by 3's offset from the wreck.
  EXPECT_NEAR(sp.origin.x(), 0.5 + 0.08, 1e-12);
  EXPECT_NEAR(sp.origin.y(), 0.5 + 0.10, 1e-12);
  EXPECT_NEAR(sp.apogee.x(), 0.2 + 0.08, 1e-12);
  EXPECT_NEAR(sp.apogee.y(), 0.9 + 0.10, 1e-12);
  for (const Assignment& a : p.assignments) {
    if (a.robot == 3) {
      EXPECT_EQ(a.role, Role::bypass);
    }
    if (a.robot == 2 || a.robot == 4) {
      EXPECT_EQ(a.role, Role::flock);
      EXPECT_EQ(a.ref, 3u);  // behind the new sub-leader, at the offset held now
      const Slot now = flock_slot_now(troop[2].pose, troop[a.robot - 1].pose, M_PI, s.sbc.d);
      EXPECT_NEAR(a.l_d, now.l, 1e-12);
      EXPECT_NEAR(a.psi_d, now.psi, 1e-12);
    }
  }
}

TEST(LobeSuccession, ALiveSubLeaderKeepsItsLobeAndALobeWithNoneLeftIsDropped) {
  const Scenario s = oblique();
  LocalInfo p = one_lobe();
  const std::vector<RobotState> live = {at(1, 0.3, 0.7), at(2, 0.45, 0.62), at(3, 0.38, 0.8),
                                        at(4, 0.5, 0.75)};
  const LocalInfo before = p;
  EXPECT_FALSE(hand_over_lost_subleaders(p, live, s));
  EXPECT_EQ(p.subleaders.front().robot, 1u);
  ASSERT_EQ(p.assignments.size(), before.assignments.size());
  for (std::size_t i = 0; i < p.assignments.size(); ++i) {
    EXPECT_EQ(p.assignments[i].role, before.assignments[i].role);
    EXPECT_EQ(p.assignments[i].ref, before.assignments[i].ref);
  }
  const std::vector<RobotState> all_lost = {at(1, 0.3, 0.7, true), at(2, 0.45, 0.62, true),
                                            at(3, 0.38, 0.8, true), at(4, 0.5, 0.75, true)};
  EXPECT_TRUE(hand_over_lost_subleaders(p, all_lost, s));
  EXPECT_TRUE(p.subleaders.empty());
}

// Troop 2 of paper-oblique goes east to (1.4, 0). Led by its first robot (5),
// its corridor runs along 5's heading; led by a successor (6), which heads
// 0.6 rad off to go round 5's wreck, along its way to the target.
TEST(LobeSuccession, ASuccessorLedTroopsCorridorRunsAlongItsWayNotItsHeading) {
  const Scenario s = oblique();
  GroupInfo g;
  g.troop = 2;
  g.leader = 5;
  g.target = {1.4, 0};
  g.centroid = {-0.8, 0};
  g.leader_pose = {-0.75, 0.1, 0.6};
  g.leader_twist.v = 0.1;
  g.hull = {{6, {-0.75, 0.1, 0.6}}, {7, {-0.85, -0.1, 0}}};
  const Corridor first = corridor_against(s, g);
  EXPECT_NEAR(std::atan2(first.dir.y(), first.dir.x()), 0.6, 1e-12);
  g.leader = 6;
  const Corridor successor = corridor_against(s, g);
  EXPECT_NEAR(successor.dir.x(), 1, 1e-12);
  EXPECT_NEAR(successor.dir.y(), 0, 1e-12);
  EXPECT_NEAR(successor.speed, 0.1, 1e-12);
  // Its extents are measured across the way: 0.1 m each side, and a body.
  EXPECT_NEAR(successor.half_width, 0.1 + s.drive.body_radius, 1e-12);
  // Arrived, it has no way on: gone round where it stands, as before.
  g.mode = TroopMode::arrived;
  const Corridor parked = corridor_against(s, g);
  EXPECT_NEAR(std::atan2(parked.dir.y(), parked.dir.x()), 0.6, 1e-12);
}

// Robot 2 flocks 0.2 m behind sub-leader 1, which waits at its apogee; robot
// 3, lost, stands on 2's flock point. Driven tick by tick (unicycle, dt), 2
// never comes within two bodies and a margin of the wreck and stops beside
// it, clear of it; with no wreck it ends on its flock point.
Vec2 where_the_follower_stops(bool wreck_on_the_point, double* closest) {
  const Scenario s = oblique();
  const TroopSpec& t = s.troops.front();
  LocalInfo p = one_lobe();
  p.assignments[1].psi_d = M_PI;  // behind 1, against forward: the point (0.2, 0)
  p.assignments[1].l_d = 0.2;
  Observation obs;
  obs.troop = {at(1, 0, 0), at(2, 0.45, 0.03), at(3, 0.2, 0.005, wreck_on_the_point),
               at(4, 1.5, 1.5)};
  for (RobotState& st : obs.troop) st.pose.theta = M_PI;
  TroopMotion motion(s, t, 1);
  *closest = 1e9;
  for (Tick k = 1; k < 600; ++k) {
    obs.tick = k;
    p.tick = k - 1;
    RobotState& me = obs.troop[1];
    const Twist u = motion.execute(obs, 0, p);
    me.pose.x += u.v * std::cos(me.pose.theta) * s.dt;
    me.pose.y += u.v * std::sin(me.pose.theta) * s.dt;
    me.pose.theta += u.w * s.dt;
    me.applied = u;
    if (wreck_on_the_point)
      *closest = std::min(*closest, (me.pose.position() - obs.troop[2].pose.position()).norm());
  }
  return obs.troop[1].pose.position();
}

TEST(LobeSuccession, AFollowerOfALobeStopsBesideAMateLostOnItsFlockPoint) {
  const Scenario s = oblique();
  double closest = 0;
  const Vec2 free = where_the_follower_stops(false, &closest);
  // Flocks on to its point (its control point, d ahead of the axle, on it).
  EXPECT_LT((free - Vec2(0.2, 0)).norm(), s.sbc.d + 0.01) << free.transpose();
  const Vec2 beside = where_the_follower_stops(true, &closest);
  const Vec2 wreck(0.2, 0.005);
  EXPECT_GE(closest, pass_keep(s));
  EXPECT_NEAR((beside - wreck).norm(), wreck_keep(s), 0.02) << beside.transpose();
}

}  // namespace
}  // namespace shoal
