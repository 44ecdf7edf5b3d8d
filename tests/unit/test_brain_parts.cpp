// Unit tests of TroopBrain's parts on their own (core/method/motion, reunion,
// pair_decision), on plain states and plans of the head-on scenario: no
// TroopBrain, no World.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "method/motion.h"
#include "method/pair_decision.h"
#include "method/reunion.h"
#include "method/troop_brain.h"
#include "scenario/scenario_loader.h"

namespace shoal {
namespace {

Scenario head_on() {
  return load_scenario_file(std::string(SHOAL_SOURCE_DIR) + "/scenarios/paper-head-on.yaml");
}

/// Troop t's robots on their start poses.
std::vector<RobotState> at_start(const Scenario& s, const TroopSpec& t) {
  std::vector<RobotState> troop;
  for (std::size_t i = 0; i < t.robots.size(); ++i) {
    RobotState st;
    st.id = t.robots[i];
    st.troop = t.id;
    st.pose = start_pose(s, t, i);
    troop.push_back(st);
  }
  return troop;
}

TEST(BrainParts, RobotIndexFollowsTheTroopOrder) {
  const Scenario s = head_on();
  const TroopSpec& t = s.troops.front();
  for (std::size_t i = 0; i < t.robots.size(); ++i) EXPECT_EQ(robot_index(t, t.robots[i]), i);
  EXPECT_EQ(robot_index(t, 9999), t.robots.size());
  EXPECT_GT(formation_radius(s, t), 0);
}

TEST(BrainParts, WayAheadWithoutDetourIsStraightToTheOwnGoal) {
  const Scenario s = head_on();
  const TroopSpec& t = s.troops.front();
  const TroopMotion motion(s, t, 0);
  const RobotState me = at_start(s, t).front();
  const std::vector<Vec2> way = motion.way_ahead(me);
  ASSERT_EQ(way.size(), 2u);
  EXPECT_EQ(way[0], me.pose.position());
  EXPECT_EQ(way[1], goal_pose(s, t, 0).position());
  EXPECT_EQ(motion.detour_around(), 0u);
}

TEST(BrainParts, ClearingARiskSendsABypassToItsReunion) {
  LocalInfo p;
  p.risk = p.priority = true;
  p.epoch = 7;
  p.speed_cap = 0.02;
  p.route_shift = 0.1;
  p.maneuver = Maneuver::yield;
  p.mode = TroopMode::bifurcation;
  PairDecision::clear_risk(p);
  EXPECT_FALSE(p.risk);
  EXPECT_FALSE(p.priority);
  EXPECT_EQ(p.epoch, 0u);
  EXPECT_EQ(p.speed_cap, -1);
  EXPECT_EQ(p.route_shift, 0);
  EXPECT_EQ(p.maneuver, Maneuver::none);
  EXPECT_EQ(p.mode, TroopMode::unification);
}

TEST(BrainParts, NoFreshPeerSampleDecidesNothing) {
  const Scenario s = head_on();
  const auto rules = make_strategy_rules(s.strategy);
  PairDecision pair(s, s.troops[0]);
  Observation obs;
  obs.tick = 10;
  obs.troop = at_start(s, s.troops[0]);
  GroupInfo own, peer;
  own.troop = s.troops[0].id;
  own.tick = 9;
  peer.troop = s.troops[1].id;
  peer.tick = 5;  // stale
  obs.groups_prev = {peer};
  LocalInfo p;
  EXPECT_EQ(pair.decide(p, obs, own, nullptr, *rules), nullptr);
  EXPECT_FALSE(p.risk);
}

TEST(BrainParts, ATroopInOneSetIsReunited) {
  const Scenario s = head_on();
  const TroopSpec& t = s.troops.front();
  const auto rules = make_strategy_rules(s.strategy);
  Reunion reunion(s, t);
  Observation obs;
  obs.troop = at_start(s, t);
  LocalInfo p;
  p.mode = TroopMode::unification;
  p.speed_cap = 0.01;
  p.assignments.push_back({});
  reunion.unify(p, obs, 0, *rules);
  EXPECT_EQ(p.mode, TroopMode::reaching);
  EXPECT_TRUE(p.assignments.empty());
  EXPECT_EQ(p.speed_cap, -1);
}

TEST(BrainParts, AStrayRobotSteersAloneForItsSlot) {
  const Scenario s = head_on();
  const TroopSpec& t = s.troops.front();
  const auto rules = make_strategy_rules(s.strategy);
  Reunion reunion(s, t);
  Observation obs;
  obs.troop = at_start(s, t);
  obs.troop.back().pose.y += 1.0;  // far from every other robot: a set of its own
  LocalInfo p;
  p.mode = TroopMode::unification;
  reunion.unify(p, obs, 0, *rules);
  EXPECT_EQ(p.mode, TroopMode::unification);
  ASSERT_EQ(p.assignments.size(), t.robots.size());
  EXPECT_DOUBLE_EQ(p.speed_cap, 0.5 * t.cruise_speed);  // the leader waits for the others
  for (const Assignment& a : p.assignments) {
    if (a.robot == t.robots.front()) {
      EXPECT_EQ(a.role, Role::route);
    }
    if (a.robot == t.robots.back()) {
      EXPECT_EQ(a.role, Role::slot);
    }
  }
}

}  // namespace
}  // namespace shoal
