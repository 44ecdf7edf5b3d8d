// Unit tests of core/method/lobe_succession: a lobe whose sub-leader is lost
// goes on behind the next of its robots, on the lost one's path moved by
// where that robot stands, and a lobe is placed against the way of a troop
// led by a successor, not against that successor's heading.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "control/flocking.h"
#include "method/lobe_succession.h"
#include "scenario/scenario_loader.h"

namespace shoal {
namespace {

Scenario oblique() {
  return load_scenario_file(std::string(SHOAL_SOURCE_DIR) + "/scenarios/paper-oblique.yaml");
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
}

}  // namespace
}  // namespace shoal
