// A leader without a decision of its own inherits the one its peer echoes in
// GroupInfo; without its peer's sample, or with only a stale one, it holds and
// decides nothing new (docs/method.md "Priority").
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "decision_harness.h"
#include "method/risk.h"

namespace shoal {
namespace {

using namespace test;

// ---------------------------------------------------------------- inheritance

/// A fresh brain for a troop's leader, stepped once at tick 0 (it publishes its
/// first GroupInfo), and the states it was stepped with.
struct FreshLeader {
  FreshLeader(const Scenario& sc, RobotId id)
      : s(sc), brain(sc, id), world(World::from_scenario(sc)) {
    Observation obs = observe(0);
    const Decision d = brain.step(obs);
    EXPECT_TRUE(d.local && d.group);
    EXPECT_FALSE(d.local->risk);
    first = *d.group;
  }
  Observation observe(Tick k) const {
    Observation obs;
    obs.tick = k;
    for (RobotId r : brain.troop_robots()) {
      RobotState st = world.states()[world.index_of(r)];
      st.tick = k;
      obs.troop.push_back(st);
    }
    return obs;
  }
  Decision step(Tick k, std::vector<GroupInfo> peers) {
    Observation obs = observe(k);
    obs.groups_prev = std::move(peers);
    const Decision d = brain.step(obs);
    EXPECT_TRUE(d.local && d.group);
    return d;
  }
  const Scenario& s;
  TroopBrain brain;
  World world;
  GroupInfo first;
};

TEST(Decision, EchoedDecisionIsInheritedByALeaderWithoutOne) {
  const Scenario s = shipped_scenario("paper-head-on");
  // Troop 2's real first sample: in risk with troop 1, and with the larger f.
  const GroupInfo peer0 = FreshLeader(s, 5).first;
  ASSERT_EQ(peer0.troop, 2u);
  {
    SCOPED_TRACE("no echo: troop 1 decides itself, troop 2 has priority");
    FreshLeader l(s, 1);
    const Decision d = l.step(1, {peer0});
    EXPECT_TRUE(d.local->risk);
    EXPECT_EQ(d.local->epoch, 2u);  // the tick it was taken + 1
    EXPECT_FALSE(d.local->priority);
    EXPECT_EQ(d.group->decision_priority, 2u);
  }
  {
    SCOPED_TRACE("an echo that gives troop 1 priority, against f: inherited");
    FreshLeader l(s, 1);
    GroupInfo g = peer0;
    g.decision_epoch = 1;
    g.decision_peer = 1;
    g.decision_priority = 1;
    const Decision d = l.step(1, {g});
    EXPECT_TRUE(d.local->risk);
    EXPECT_EQ(d.local->peer, 2u);
    EXPECT_EQ(d.local->epoch, 1u);
    EXPECT_TRUE(d.local->priority);
    EXPECT_EQ(d.local->mode, TroopMode::maintenance);
    EXPECT_EQ(d.local->maneuver, Maneuver::none);
    EXPECT_TRUE(d.local->assignments.empty());
    // It echoes what it obeys.
    EXPECT_EQ(d.group->decision_epoch, 1u);
    EXPECT_EQ(d.group->decision_peer, 2u);
    EXPECT_EQ(d.group->decision_priority, 1u);
  }
  {
    SCOPED_TRACE("an echo that gives troop 2 priority: inherited with its epoch");
    FreshLeader l(s, 1);
    GroupInfo g = peer0;
    g.decision_epoch = 1;
    g.decision_peer = 1;
    g.decision_priority = 2;
    const Decision d = l.step(1, {g});
    EXPECT_TRUE(d.local->risk);
    EXPECT_EQ(d.local->epoch, 1u);
    EXPECT_FALSE(d.local->priority);
    EXPECT_EQ(d.local->maneuver, Maneuver::pending);  // far yet: the bypass is planned
    EXPECT_EQ(d.group->decision_priority, 2u);
  }
  {
    SCOPED_TRACE("an echo about another troop is not ours: decided afresh");
    FreshLeader l(s, 1);
    GroupInfo g = peer0;
    g.decision_epoch = 1;
    g.decision_peer = 7;
    g.decision_priority = 7;
    const Decision d = l.step(1, {g});
    EXPECT_TRUE(d.local->risk);
    EXPECT_EQ(d.local->epoch, 2u);
    EXPECT_FALSE(d.local->priority);
  }
}

TEST(Decision, EchoIsInheritedWithoutGeometricRiskAndNotAfterItCleared) {
  const Scenario s = shipped_scenario("paper-head-on");
  FreshLeader l(s, 1);
  // A peer far away and moving away: no geometric risk at all.
  GroupInfo far;
  far.troop = 2;
  far.leader = 5;
  far.tick = 0;
  far.leader_pose = {30.0, 30.0, 0.7853981633974483};
  far.leader_twist = {0.1, 0};
  far.centroid = {30.0, 30.0};
  far.hull = {{5, far.leader_pose}};
  far.size = 3;
  far.cruise_speed = 0.1;
  far.initial_distance = 2.6;
  far.remaining_distance = 2.0;
  const RiskParams rp;
  ASSERT_FALSE(risk_raised(l.first, far, rp));
  // Without an echo: nothing.
  EXPECT_FALSE(l.step(1, {far}).local->risk);
  // With one: inherited, although the geometry shows no risk.
  GroupInfo echo = far;
  echo.decision_epoch = 5;
  echo.decision_peer = 1;
  echo.decision_priority = 2;
  // Each tick gets the peer's sample stamped k - 1.
  const auto at = [&](Tick k) {
    GroupInfo g = echo;
    g.tick = k - 1;
    return g;
  };
  Decision d = l.step(2, {at(2)});
  EXPECT_TRUE(d.local->risk);
  EXPECT_EQ(d.local->epoch, 5u);
  EXPECT_FALSE(d.local->priority);
  // Next tick the risk clears (apart and moving apart) ...
  d = l.step(3, {at(3)});
  EXPECT_FALSE(d.local->risk);
  EXPECT_EQ(d.group->decision_epoch, 0u);
  // ... and the same, cleared, decision is not inherited again ...
  d = l.step(4, {at(4)});
  EXPECT_FALSE(d.local->risk);
  // ... while a newer one is.
  echo.decision_epoch = 9;
  d = l.step(5, {at(5)});
  EXPECT_TRUE(d.local->risk);
  EXPECT_EQ(d.local->epoch, 9u);
}

TEST(Decision, LeaderWithoutItsPeersSampleHolds) {
  const Scenario s = shipped_scenario("paper-head-on");
  FreshLeader peer(s, 5);
  FreshLeader l(s, 1);
  // Tick 1 without the peer's sample of tick 0: no decision.
  Decision d = l.step(1, {});
  EXPECT_FALSE(d.local->risk);
  EXPECT_EQ(d.group->decision_epoch, 0u);
  // Tick 2 with the peer's sample of tick 1: decides.
  const GroupInfo peer1 = *peer.step(1, {}).group;
  ASSERT_EQ(peer1.tick, 1u);
  d = l.step(2, {peer1});
  ASSERT_TRUE(d.local->risk);
  const LocalInfo decided = *d.local;
  // Tick 3 without it again: the decision and the plan are held, not dropped.
  d = l.step(3, {});
  EXPECT_TRUE(same_plan(*d.local, decided));
  EXPECT_EQ(d.group->decision_epoch, decided.epoch);
}

// ---------------------------------------------------------------- stale samples

TEST(Decision, StaleSampleTakesNoDecision) {
  const Scenario s = shipped_scenario("paper-head-on");
  const GroupInfo peer0 = FreshLeader(s, 5).first;
  FreshLeader l(s, 1);
  EXPECT_FALSE(l.step(1, {}).local->risk);
  // At tick 2 it has only the peer's sample of tick 0, not of tick 1: it must hold.
  const Decision d = l.step(2, {peer0});
  EXPECT_FALSE(d.local->risk) << "decided from a stale sample (stamped 0 at tick 2)";
  EXPECT_EQ(d.group->decision_epoch, 0u);
}

TEST(Decision, StaleSamplesNeverGiveTwoSplits) {
  Scenario s = twin_troops(1, 2);
  // Far apart, so that the risk shows up only after a few seconds of driving
  // (the scores have moved by then).
  s.troops[0].start = {-2.5, 0.0, 0.0};
  s.troops[0].target = {2.0, 0.0};
  s.troops[1].start = {2.5, 0.0, 3.141592653589793};
  s.troops[1].target = {-2.0, 0.0};
  Harness h(s);
  h.stale = true;  // what realtime mode hands a leader: the newest sample not after k - 1
  h.delay = [](TroopId from, TroopId, Tick) -> Tick { return from == 2 ? 1 : 0; };
  h.run();
  check_two_leader_run(h, 1, 2);
  expect_everyone_home(h);
}

}  // namespace
}  // namespace shoal
