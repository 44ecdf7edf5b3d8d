// Unit tests of core/method/arbitration: risk clusters, the order of a
// cluster (priority, active, standby), latching, re-arbitration once the
// priority and active troops are clear of each other, and the hold when a
// sample is missing (ALGORITHM.md section 5, more than two troops).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/angle.h"
#include "method/arbitration.h"
#include "method/troop_plan.h"

namespace shoal {
namespace {

/// A troop of hull radius 0.15 at `centre`, heading theta at speed v toward a
/// target 3 m ahead, with f set by its remaining distance.
GroupInfo troop(TroopId id, Vec2 centre, double theta, double v, Tick tick = 10) {
  GroupInfo g;
  g.troop = id;
  g.tick = tick;
  g.leader = id * 100 + 1;
  g.leader_pose = {centre.x(), centre.y(), theta};
  g.leader_twist = {v, 0};
  g.centroid = centre;
  g.hull_radius = 0.15;
  g.cruise_speed = v;
  g.size = 3;
  g.target = centre + 3.0 * Vec2(std::cos(theta), std::sin(theta));
  g.remaining_distance = 3.0;
  g.initial_distance = 4.0;
  return g;
}

/// Four troops 1 m from a crossroads, each heading through it; speeds (and so
/// f) 0.10, 0.095, 0.09, 0.085 for troops 1..4.
std::vector<GroupInfo> crossroads(Tick tick = 10) {
  return {troop(1, {-1, 0}, 0, 0.10, tick), troop(2, {0, -1}, kPi / 2, 0.095, tick),
          troop(3, {1, 0}, kPi, 0.09, tick), troop(4, {0, 1}, -kPi / 2, 0.085, tick)};
}

ArbiterParams params() {
  return ArbiterParams{};
}

TEST(Arbitration, ClustersAreTheRiskGraphsComponents) {
  auto groups = crossroads();
  groups.push_back(troop(5, {10, 10}, 0, 0.1));   // far away, alone
  groups.push_back(troop(7, {10, -10}, 0, 0.1));  // a head-on pair, far away
  groups.push_back(troop(6, {12, -10}, kPi, 0.1));
  const auto c = risk_clusters(groups, RiskParams{});
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0], (std::vector<TroopId>{1, 2, 3, 4}));
  EXPECT_EQ(c[1], (std::vector<TroopId>{5}));
  EXPECT_EQ(c[2], (std::vector<TroopId>{6, 7}));
}

TEST(Arbitration, ClusterIsConnectedThroughAChainNotOnlyPairs) {
  // All heading east: 1 (fast) closes on 2 (slow), which closes on 3 (standing);
  // 1 and 3 are too far apart to meet within the horizon.
  std::vector<GroupInfo> g = {troop(1, {-1.2, 0}, 0, 0.1), troop(2, {0, 0}, 0, 0.05),
                              troop(3, {0.8, 0}, 0, 0.0)};
  const RiskParams rp;
  ASSERT_FALSE(risk_raised(g[0], g[2], rp));
  ASSERT_TRUE(risk_raised(g[0], g[1], rp));
  ASSERT_TRUE(risk_raised(g[1], g[2], rp));
  const auto c = risk_clusters(g, rp);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0], (std::vector<TroopId>{1, 2, 3}));
}

TEST(Arbitration, OrderIsArrivedFirstThenFThenLowerId) {
  auto g = crossroads();
  std::vector<const GroupInfo*> all;
  for (const auto& x : g) all.push_back(&x);
  Arbitration a = arbitrate(all, 10, params());
  EXPECT_EQ(a.priority, 1u);
  // Troop 3 comes head-on in 1's corridor: it cannot wait, so it is the
  // active troop before 2 (next by f), which can.
  EXPECT_EQ(a.active, 3u);
  EXPECT_EQ(a.standby, (std::vector<TroopId>{2, 4}));
  EXPECT_EQ(a.epoch, 11u);
  EXPECT_EQ(a.cluster, 1u);
  EXPECT_EQ(a.members(), (std::vector<TroopId>{1, 2, 3, 4}));
  // A troop that has arrived cannot move aside: it goes first, whatever f.
  // The active troop is the first by f whose way it is in: troop 2, heading
  // north through the spot where 4 stands (1 and 3 pass 1 m from it).
  g[3].mode = TroopMode::arrived;
  g[3].leader_twist.v = 0;
  a = arbitrate(all, 10, params());
  EXPECT_EQ(a.priority, 4u);
  EXPECT_EQ(a.active, 2u);
  EXPECT_EQ(a.standby, (std::vector<TroopId>{1, 3}));
  // Equal f: the lower id.
  g[3].mode = TroopMode::maintenance;
  for (auto& x : g) x.cruise_speed = 0.09;
  a = arbitrate(all, 10, params());
  EXPECT_EQ(a.priority, 1u);
  EXPECT_EQ(a.active, 3u);
}

TEST(Arbitration, ATroopThatCannotWaitIsTheActiveOneIfInFormation) {
  auto g = crossroads();
  std::vector<const GroupInfo*> all;
  for (const auto& x : g) all.push_back(&x);
  ASSERT_TRUE(cannot_wait(g[2], g[0], params().body_radius, params().risk.clearance));
  ASSERT_FALSE(cannot_wait(g[1], g[0], params().body_radius, params().risk.clearance));
  EXPECT_EQ(arbitrate(all, 10, params()).active, 3u);
  // Reuniting (not in formation) it cannot go round 1 yet: the order by f.
  g[2].mode = TroopMode::unification;
  EXPECT_EQ(arbitrate(all, 10, params()).active, 2u);
  // Gone far east, past 1's target: it can wait there; 2 first by f.
  g[2] = troop(3, {6, 0}, kPi, 0.09);
  EXPECT_EQ(arbitrate(all, 10, params()).active, 2u);
}

TEST(Arbitration, ANewcomerThatCannotWaitTakesOverFromAnActiveTroopThatCan) {
  const auto without_3 = [](Tick k) {
    auto g = crossroads(k);
    g.erase(g.begin() + 2);
    return g;
  };
  // 1, 2 and 4 meet: 1 goes first, 2 (next by f, free to wait) answers it.
  Arbiter arb(params());
  ASSERT_TRUE(arb.update(10, without_3(10), {1, 2, 4}));
  ASSERT_EQ(arb.current().size(), 1u);
  ASSERT_EQ(arb.current().front().active, 2u);
  // Troop 3 joins head-on in 1's corridor: it cannot wait, and 2 has not begun
  // to go round 1, so 3 answers 1 instead; 2 waits. The decision keeps its
  // epoch: it is still the oldest when clusters merge.
  auto g = crossroads(11);
  ASSERT_TRUE(cannot_wait(g[2], g[0], params().body_radius, params().risk.clearance));
  ASSERT_TRUE(arb.update(11, g, {1, 2, 3, 4}));
  ASSERT_EQ(arb.current().size(), 1u);
  Arbitration a = arb.current().front();
  EXPECT_EQ(a.priority, 1u);
  EXPECT_EQ(a.active, 3u);
  EXPECT_EQ(a.standby, (std::vector<TroopId>{2, 4}));
  EXPECT_EQ(a.epoch, 11u);
  EXPECT_FALSE(a.follows);

  // Had 2 begun its bypass, it goes on and 3 joins on standby (its own leader
  // makes it active: it cannot wait).
  Arbiter begun(params());
  ASSERT_TRUE(begun.update(10, without_3(10), {1, 2, 4}));
  g = crossroads(11);
  g[1].mode = TroopMode::bifurcation;
  ASSERT_TRUE(begun.update(11, g, {1, 2, 3, 4}));
  a = begun.current().front();
  EXPECT_EQ(a.active, 2u);
  EXPECT_EQ(a.standby, (std::vector<TroopId>{3, 4}));
  EXPECT_EQ(a.epoch, 11u);
  // Nor does a newcomer take over from an active troop that cannot wait either.
  Arbiter both(params());
  auto close = without_3(10);
  close[1] = troop(2, {0, -0.05}, kPi / 2, 0.095, 10);
  ASSERT_TRUE(cannot_wait(close[1], close[0], params().body_radius, params().risk.clearance));
  ASSERT_TRUE(both.update(10, close, {1, 2, 4}));
  g = crossroads(11);
  g[1] = troop(2, {0, -0.05}, kPi / 2, 0.095, 11);
  ASSERT_TRUE(both.update(11, g, {1, 2, 3, 4}));
  EXPECT_EQ(both.current().front().active, 2u);
}

TEST(Arbitration, TheActiveTroopIsHandedOverOncePerDecision) {
  // 1 heads east; 2 north and 3 south of its corridor, 1.5 m ahead, each 1 cm
  // outside its edge and closing on it; 1's heading wobbles by 0.03 rad, so
  // that one tick 2 cannot wait and 3 can, the next the other way round.
  const double edge = 0.15 + 2 * params().body_radius + params().risk.clearance;
  const auto at = [&](Tick k) {
    const double wobble = k == 10 ? 0 : (k % 2 ? -0.03 : 0.03);
    GroupInfo n = troop(2, {0.5, edge - 0.15 + 0.01}, -kPi / 2, 0.01, k);
    GroupInfo s = troop(3, {0.5, -(edge - 0.15 + 0.01)}, kPi / 2, 0.009, k);
    n.hull_radius = s.hull_radius = 0.05;
    return std::vector<GroupInfo>{troop(1, {-1, 0}, wobble, 0.10, k), n, s};
  };
  Arbiter arb(params());
  std::size_t changes = 0;
  TroopId last = 0;
  bool both_ways = false;
  for (Tick k = 10; k < 18; ++k) {
    const auto g = at(k);
    both_ways |= cannot_wait(g[1], g[0], params().body_radius, params().risk.clearance) &&
                 !cannot_wait(g[2], g[0], params().body_radius, params().risk.clearance) &&
                 k % 2 == 0;
    ASSERT_TRUE(arb.update(k, g, {1, 2, 3}));
    ASSERT_EQ(arb.current().size(), 1u) << "tick " << k;
    const Arbitration& a = arb.current().front();
    EXPECT_EQ(a.epoch, 11u);
    if (last && a.active != last) ++changes;
    last = a.active;
  }
  ASSERT_TRUE(both_ways) << "the wobble never made the two troops trade places";
  EXPECT_EQ(changes, 1u) << "the role traded back and forth";
}

TEST(Arbitration, AnArrivedTroopNobodyHasToGoRoundDoesNotLead) {
  auto g = crossroads();
  // Troop 4 has arrived 2 m north-east of the crossroads, out of everyone's
  // way: the cluster is led by the first troop by f, 1, and 4 waits.
  g[3] = troop(4, {1.5, 1.5}, 0, 0.0);
  g[3].mode = TroopMode::arrived;
  std::vector<const GroupInfo*> all;
  for (const auto& x : g) all.push_back(&x);
  const Arbitration a = arbitrate(all, 10, params());
  EXPECT_EQ(a.priority, 1u);
  EXPECT_EQ(a.active, 3u);  // head-on in 1's corridor: it cannot wait
  EXPECT_EQ(a.standby, (std::vector<TroopId>{2, 4}));
}

TEST(Arbitration, ATroopAnotherIsHalfWayRoundGoesFirst) {
  auto g = crossroads();
  std::vector<const GroupInfo*> all;
  for (const auto& x : g) all.push_back(&x);
  // Troop 4 is half-way round troop 2 by their two-troop decision (2 the
  // priority one) when the cluster forms: 2 leads, ahead of 1 (first by f),
  // so that 4's bypass is not cut across by a new priority troop.
  g[3].mode = TroopMode::bifurcation;
  g[3].decision_epoch = 5;
  g[3].decision_peer = 2;
  g[3].decision_priority = 2;
  EXPECT_EQ(arbitrate(all, 10, params()).priority, 2u);
  // Not once that decision is over, nor when 4 is the priority troop of it.
  g[3].decision_epoch = 0;
  EXPECT_EQ(arbitrate(all, 10, params()).priority, 1u);
  g[3].decision_epoch = 5;
  g[3].decision_priority = 4;
  EXPECT_EQ(arbitrate(all, 10, params()).priority, 1u);
  // Nor when 4 has ended that bypass and reunites.
  g[3].decision_priority = 2;
  g[3].mode = TroopMode::unification;
  EXPECT_EQ(arbitrate(all, 10, params()).priority, 1u);
  // Nor when 2 is itself half-way round 3: it finishes that bypass first.
  g[3].mode = TroopMode::bifurcation;
  g[1].mode = TroopMode::bifurcation;
  g[1].decision_epoch = 4;
  g[1].decision_peer = 3;
  g[1].decision_priority = 3;
  EXPECT_EQ(arbitrate(all, 10, params()).priority, 3u);
}

TEST(Arbitration, ATroopStandingWhereAnotherEndsGoesBeforeIt) {
  auto g = crossroads();
  std::vector<const GroupInfo*> all;
  for (const auto& x : g) all.push_back(&x);
  // Troop 1 (first by f) is to end where troop 4 waits: 4 goes first, then
  // the others by f; 1 would otherwise wait short of its own target for ever.
  g[3].leader_twist.v = 0;
  g[0].target = g[3].centroid + Vec2(0.1, 0.0);
  Arbitration a = arbitrate(all, 10, params());
  EXPECT_EQ(a.priority, 4u);
  // A target clear of the troop standing there: the order by f again.
  g[0].target = g[3].centroid + Vec2(0.8, 0.0);
  a = arbitrate(all, 10, params());
  EXPECT_EQ(a.priority, 1u);
}

TEST(Arbitration, ArbiterLatchesUntilThePriorityAndActiveTroopsAreClear) {
  Arbiter arb(params());
  const std::vector<TroopId> live = {1, 2, 3, 4};
  ASSERT_TRUE(arb.update(10, crossroads(10), live));
  ASSERT_EQ(arb.current().size(), 1u);
  const Arbitration first = arb.current().front();
  EXPECT_EQ(first.priority, 1u);
  EXPECT_EQ(first.active, 3u);
  // The scores flip (troop 4 suddenly fastest): the decision stands.
  auto flipped = crossroads(11);
  flipped[3].cruise_speed = 0.129;
  flipped[0].cruise_speed = 0.05;
  ASSERT_TRUE(arb.update(11, flipped, live));
  ASSERT_EQ(arb.current().size(), 1u);
  EXPECT_EQ(arb.current().front(), first);
  EXPECT_EQ(arb.of(3), &arb.current().front());
}

TEST(Arbitration, ClusterIsArbitratedAgainOnceThePairIsThrough) {
  Arbiter arb(params());
  const std::vector<TroopId> live = {1, 2, 3, 4};
  ASSERT_TRUE(arb.update(10, crossroads(10), live));
  // Troop 1 (priority) has gone far past troop 2, which is moving on away
  // from it (and 3, the active troop, behind it); 3 and 4 still meet 2 at the
  // crossroads.
  auto later = crossroads(40);
  later[0] = troop(1, {3, 0}, 0, 0.10, 40);
  later[1] = troop(2, {0, 0.2}, kPi / 2, 0.095, 40);
  ASSERT_TRUE(arb.update(40, later, live));
  ASSERT_EQ(arb.current().size(), 1u);
  const Arbitration& again = arb.current().front();
  EXPECT_EQ(again.epoch, 41u);
  EXPECT_EQ(again.members(), (std::vector<TroopId>{2, 3, 4}));
  EXPECT_EQ(again.priority, 2u);  // the largest f left
  // 3 (f next) goes west behind 2, which heads north away from its line;
  // 4 comes south head-on at 2: 4 is the one with something to avoid.
  EXPECT_EQ(again.active, 4u);
  EXPECT_EQ(arb.of(1), nullptr);
}

TEST(Arbitration, ADecisionHoldsUntilThePriorityTroopIsThroughEveryMember) {
  Arbiter arb(params());
  const std::vector<TroopId> live = {1, 2, 3, 4};
  ASSERT_TRUE(arb.update(10, crossroads(10), live));
  ASSERT_EQ(arb.current().front().priority, 1u);
  ASSERT_EQ(arb.current().front().active, 3u);
  // Troop 3 (active) has turned back east, away from 1: their risk clears,
  // but 1 is at the crossroads, slower now, still meeting 2 and 4 there: the
  // decision stands (a new priority troop would start across them).
  auto later = crossroads(30);
  later[0] = troop(1, {-0.1, 0}, 0, 0.02, 30);
  later[0].remaining_distance = 0.5;  // f would rank it last
  later[1] = troop(2, {0, -0.5}, kPi / 2, 0.095, 30);
  later[2] = troop(3, {2.5, 0}, 0, 0.09, 30);
  later[3] = troop(4, {0, 0.5}, -kPi / 2, 0.085, 30);
  ASSERT_TRUE(decision_cleared(later[0], later[2], false, params().risk, params().body_radius))
      << "the pair must have cleared, or the decision stands for that alone";
  ASSERT_TRUE(arb.update(30, later, live));
  ASSERT_EQ(arb.current().size(), 1u);
  EXPECT_EQ(arb.current().front().epoch, 11u);
  EXPECT_EQ(arb.current().front().priority, 1u);  // not stopped half-way across
  // Troop 1 is through against 2 and 4 (waiting south and north of its
  // corridor, behind it now): the decision is over; nobody meets any more.
  auto past = crossroads(60);
  past[0] = troop(1, {1.2, 0}, 0, 0.1, 60);
  past[1] = troop(2, {0, -0.8}, kPi / 2, 0.0, 60);
  past[2] = troop(3, {4.0, 0}, 0, 0.12, 60);  // drawing away from 1
  past[3] = troop(4, {0, 0.8}, -kPi / 2, 0.0, 60);
  ASSERT_TRUE(arb.update(60, past, live));
  EXPECT_EQ(arb.of(1), nullptr);
  for (const Arbitration& a : arb.current()) EXPECT_NE(a.epoch, 11u);
}

TEST(Arbitration, MissingSampleHoldsEverything) {
  Arbiter arb(params());
  const std::vector<TroopId> live = {1, 2, 3, 4};
  ASSERT_TRUE(arb.update(10, crossroads(10), live));
  const auto before = arb.current();
  // Troop 3's sample for tick 11 is missing (and an older one does not count).
  auto partial = crossroads(11);
  partial[2].tick = 10;
  EXPECT_FALSE(arb.update(11, partial, live));
  EXPECT_EQ(arb.current(), before);
  partial.erase(partial.begin() + 2);
  EXPECT_FALSE(arb.update(11, partial, live));
  EXPECT_EQ(arb.current(), before);
  // A fresh arbiter holds too: it decides nothing from a partial tick.
  Arbiter fresh(params());
  EXPECT_FALSE(fresh.update(11, partial, live));
  EXPECT_TRUE(fresh.current().empty());
}

TEST(Arbitration, LostActiveTroopIsReplacedAndANewcomerWaits) {
  Arbiter arb(params());
  ASSERT_TRUE(arb.update(10, crossroads(10), {1, 2, 3, 4}));
  ASSERT_EQ(arb.current().front().active, 3u);
  // Troop 3 (active) is lost: the three left are arbitrated again.
  auto three = crossroads(11);
  three.erase(three.begin() + 2);
  ASSERT_TRUE(arb.update(11, three, {1, 2, 4}));
  ASSERT_EQ(arb.current().size(), 1u);
  EXPECT_EQ(arb.current().front().priority, 1u);
  EXPECT_EQ(arb.current().front().active, 2u);
  EXPECT_EQ(arb.current().front().epoch, 12u);
  // A fifth troop runs into the cluster: it joins on standby, the decision stands.
  auto five = crossroads(12);
  five.erase(five.begin() + 2);
  five.push_back(troop(5, {0, -0.6}, kPi / 2, 0.12, 12));
  ASSERT_TRUE(arb.update(12, five, {1, 2, 4, 5}));
  ASSERT_EQ(arb.current().size(), 1u);
  EXPECT_EQ(arb.current().front().epoch, 12u);
  EXPECT_EQ(arb.current().front().standby, (std::vector<TroopId>{4, 5}));
  // Troop 5 is declared lost while its last sample is still in the set: it is
  // ignored, not an error, and the decision goes on without it.
  ASSERT_TRUE(arb.update(12, five, {1, 2, 4}));
  ASSERT_EQ(arb.current().size(), 1u);
  EXPECT_EQ(arb.current().front().standby, (std::vector<TroopId>{4}));
}

TEST(Arbitration, TwoTroopsAreLeftToTheTwoTroopRule) {
  Arbiter arb(params());
  std::vector<GroupInfo> pair = {troop(1, {-1, 0}, 0, 0.1), troop(2, {1, 0}, kPi, 0.1)};
  ASSERT_TRUE(arb.update(10, pair, {1, 2}));
  EXPECT_TRUE(arb.current().empty());
}

TEST(Arbitration, InheritedDecisionsAreCarriedOn) {
  Arbiter coordinator(params());
  ASSERT_TRUE(coordinator.update(10, crossroads(10), {1, 2, 3, 4}));
  // A leader's fallback takes over the coordinator's last decision, then steps
  // on the same samples as the coordinator would have: the same result.
  Arbiter fallback(params());
  fallback.inherit(coordinator.current());
  auto next = crossroads(11);
  next[3].cruise_speed = 0.129;  // would win a fresh arbitration
  ASSERT_TRUE(coordinator.update(11, next, {1, 2, 3, 4}));
  ASSERT_TRUE(fallback.update(11, next, {1, 2, 3, 4}));
  EXPECT_EQ(fallback.current(), coordinator.current());
  EXPECT_EQ(fallback.current().front().priority, 1u);
}

TEST(Arbitration, ATroopThatWentRoundThePriorityOneGoesFirstNext) {
  Arbiter arb(params());
  const std::vector<TroopId> live = {1, 2, 3, 4};
  ASSERT_TRUE(arb.update(10, crossroads(10), live));
  ASSERT_EQ(arb.current().front().priority, 1u);
  // Troop 1 is through them all; 3, which went round it (head-on), has
  // reunited and heads on west across the crossroads; 2 and 4 crawl toward it.
  auto past = crossroads(200);
  past[0] = troop(1, {1.2, 0}, 0, 0.1, 200);
  past[1] = troop(2, {0, -0.6}, kPi / 2, 0.02, 200);
  past[2] = troop(3, {0.4, 0}, kPi, 0.09, 200);
  past[2].mode = TroopMode::reaching;
  past[3] = troop(4, {0, 0.6}, -kPi / 2, 0.02, 200);
  past[1].cruise_speed = 0.095;  // held back, not slow: f ranks 2 above 3
  past[3].cruise_speed = 0.085;
  ASSERT_GT(priority_score(past[1], params().v_ceiling, params().e0, {}),
            priority_score(past[2], params().v_ceiling, params().e0, {}));
  ASSERT_TRUE(arb.update(200, past, live));
  ASSERT_EQ(arb.current().size(), 1u);
  const Arbitration& next = arb.current().front();
  EXPECT_EQ(next.members(), (std::vector<TroopId>{2, 3, 4}));
  // By f, 2 would go first; 3 stands in both their ways.
  EXPECT_EQ(next.priority, 3u);
}

TEST(Arbitration, AdoptedDecisionReplacesTheOwnOneForItsTroops) {
  Arbiter fallback(params());
  ASSERT_TRUE(fallback.update(10, crossroads(10), {1, 2, 3, 4}));
  ASSERT_EQ(fallback.current().size(), 1u);
  // The coordinator knows more history (it ran when this leader did not): its
  // word for the cluster stands, and the fallback carries it on from there.
  Arbitration theirs = fallback.current().front();
  theirs.priority = 3;
  theirs.active = 1;
  theirs.standby = {2, 4};
  fallback.adopt(theirs);
  ASSERT_EQ(fallback.current().size(), 1u);
  EXPECT_EQ(fallback.current().front(), theirs);
  ASSERT_NE(fallback.of(4), nullptr);
  EXPECT_EQ(fallback.of(4)->priority, 3u);
  ASSERT_TRUE(fallback.update(11, crossroads(11), {1, 2, 3, 4}));
  EXPECT_EQ(fallback.current().front().priority, 3u);  // latched, not retaken
  EXPECT_EQ(fallback.current().front().epoch, theirs.epoch);
}

}  // namespace
}  // namespace shoal
