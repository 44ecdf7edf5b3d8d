// Unit tests of TroopBrain's parts on their own (core/method/reunion,
// pair_decision): a cleared risk sends a bypass to its reunion, no fresh peer
// sample decides nothing, a troop reunites: no TroopBrain, no World.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "brain_samples.h"
#include "control/drive.h"
#include "control/sbc.h"
#include "control/unicycle.h"
#include "formation/formation.h"
#include "geometry/clear_path.h"
#include "geometry/polyline.h"
#include "method/motion.h"
#include "method/pair_decision.h"
#include "method/reunion.h"
#include "method/strategy.h"
#include "method/troop_brain.h"
#include "method/troop_claim.h"
#include "troop_samples.h"

namespace shoal {
namespace {

using test::at_start;
using test::head_on;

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
  // Reunion at full speed: the leader is not slowed for the others.
  EXPECT_DOUBLE_EQ(p.speed_cap, t.cruise_speed);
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
