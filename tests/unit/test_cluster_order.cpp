// Unit tests of core/method/cluster_order: which troops conflict by their
// nominal claims, who cannot wait, and the latched order of a cluster
// (docs/method.md "Order").
#include <gtest/gtest.h>

#include "method/cluster_order.h"
#include "troop_samples.h"

namespace shoal {
namespace {

ClaimParams cp() {
  return ClaimParams{};
}
ArbiterParams ap() {
  return ArbiterParams{};
}

GroupInfo troop(TroopId id, Vec2 centre, Vec2 target, double remaining, Tick tick = 10) {
  return test::wedge_troop(id, centre, target, remaining, tick);
}

std::vector<const GroupInfo*> ptrs(const std::vector<GroupInfo>& v) {
  std::vector<const GroupInfo*> out;
  for (const GroupInfo& g : v) out.push_back(&g);
  return out;
}

TEST(ClusterOrder, TroopsWhoseNominalClaimsMeetConflictAndFarOnesDoNot) {
  const std::vector<GroupInfo> g{troop(1, {-0.5, 0}, {2, 0}, 2.5), troop(2, {0.5, 0}, {-2, 0}, 2.5),
                                 troop(3, {0, 1.8}, {0, 3}, 1.2)};
  const auto e = nominal_conflicts(g, cp());
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], (std::pair<TroopId, TroopId>{1, 2}));
}

TEST(ClusterOrder, AnArrivedTroopIsAnObstacleNotAMember) {
  std::vector<GroupInfo> g{troop(1, {-0.5, 0}, {2, 0}, 2.5), troop(2, {0.5, 0}, {-2, 0}, 0)};
  g[1].mode = TroopMode::arrived;
  EXPECT_TRUE(nominal_conflicts(g, cp()).empty());
  ClusterOrders o(cp(), ap());
  o.update(10, g);
  EXPECT_TRUE(o.current().empty());
}

TEST(ClusterOrder, ATroopThatCannotWaitRanksFirstWhateverItsF) {
  // Troop 3 stands in the way of 1's nominal claim: it cannot just stop there.
  const std::vector<GroupInfo> g{troop(1, {-1.0, 0}, {2, 0}, 3.0), troop(2, {1.0, 0}, {-2, 0}, 2.0),
                                 troop(3, {-0.4, 0.05}, {-0.4, -3}, 0.5)};
  EXPECT_TRUE(cannot_wait_in(g[2], ptrs(g), cp()));
  EXPECT_FALSE(cannot_wait_in(g[1], ptrs(g), cp()));
  EXPECT_EQ(rank_cluster(ptrs(g), cp(), ap()), (std::vector<TroopId>{3, 1, 2}));
}

TEST(ClusterOrder, WithoutUrgencyTheOrderIsByFThenId) {
  const std::vector<GroupInfo> g{troop(1, {-0.8, 0}, {2, 0}, 2.0), troop(2, {0.8, 0}, {-2, 0}, 3.0),
                                 troop(3, {0, -0.9}, {0, 2}, 2.0)};
  EXPECT_EQ(rank_cluster(ptrs(g), cp(), ap()), (std::vector<TroopId>{2, 1, 3}));
}

TEST(ClusterOrder, TheOrderIsLatchedWhileFChanges) {
  std::vector<GroupInfo> g{troop(1, {-0.8, 0}, {2, 0}, 2.0), troop(2, {0.8, 0}, {-2, 0}, 3.0),
                           troop(3, {0, -0.9}, {0, 2}, 2.0)};
  ClusterOrders o(cp(), ap());
  o.update(10, g);
  ASSERT_EQ(o.current().size(), 1u);
  EXPECT_EQ(o.current()[0].order, (std::vector<TroopId>{2, 1, 3}));
  EXPECT_EQ(o.current()[0].cluster, 1u);
  g[0].remaining_distance = 4.0;  // 1 now has the largest f
  for (GroupInfo& x : g) x.tick = 11;
  o.update(11, g);
  EXPECT_EQ(o.current()[0].order, (std::vector<TroopId>{2, 1, 3}));
  EXPECT_EQ(o.rank_of(1), 2u);
  EXPECT_EQ(o.rank_of(9), 0u);
}

TEST(ClusterOrder, ANewcomerRanksLastUnlessItCannotWait) {
  std::vector<GroupInfo> g{troop(1, {-0.8, 0}, {2, 0}, 2.0), troop(2, {0.8, 0}, {-2, 0}, 1.0)};
  ClusterOrders o(cp(), ap());
  o.update(10, g);
  ASSERT_EQ(o.current().size(), 1u);
  EXPECT_EQ(o.current()[0].order, (std::vector<TroopId>{1, 2}));
  // Troop 3 joins with the largest f: still last, the pair keeps ranks 1 and 2.
  g.push_back(troop(3, {0, -0.9}, {0, 2}, 3.9, 11));
  for (GroupInfo& x : g) x.tick = 11;
  o.update(11, g);
  ASSERT_EQ(o.current().size(), 1u);
  EXPECT_EQ(o.current()[0].order, (std::vector<TroopId>{1, 2, 3}));
  // Troop 4 joins standing in 1's way: it cannot wait, so it goes first.
  g.push_back(troop(4, {-0.4, -0.05}, {-0.4, 3}, 0.3, 12));
  for (GroupInfo& x : g) x.tick = 12;
  o.update(12, g);
  EXPECT_EQ(o.current()[0].order, (std::vector<TroopId>{4, 1, 2, 3}));
}

TEST(ClusterOrder, AClusterLastsTheHorizonAfterItsLastConflictThenDissolves) {
  std::vector<GroupInfo> g{troop(1, {-0.8, 0}, {2, 0}, 2.0), troop(2, {0.8, 0}, {-2, 0}, 1.0)};
  ClusterOrders o(cp(), ap());
  o.update(10, g);
  ASSERT_EQ(o.current().size(), 1u);
  // They part: no conflict from tick 11 on.
  g = {troop(1, {-1.2, 3}, {-1.2, 4}, 1.0, 11), troop(2, {1.2, -3}, {1.2, -4}, 1.0, 11)};
  o.update(11, g);
  EXPECT_EQ(o.current().size(), 1u);
  for (GroupInfo& x : g) x.tick = 10 + cp().horizon;
  o.update(10 + cp().horizon, g);
  EXPECT_EQ(o.current().size(), 1u);
  for (GroupInfo& x : g) x.tick = 11 + cp().horizon;
  o.update(11 + cp().horizon, g);
  EXPECT_TRUE(o.current().empty());
}

TEST(ClusterOrder, AMemberThatArrivesLeavesTheOrder) {
  std::vector<GroupInfo> g{troop(1, {-0.8, 0}, {2, 0}, 2.0), troop(2, {0.8, 0}, {-2, 0}, 3.0),
                           troop(3, {0, -0.9}, {0, 2}, 2.0)};
  ClusterOrders o(cp(), ap());
  o.update(10, g);
  g[1].mode = TroopMode::arrived;
  for (GroupInfo& x : g) x.tick = 11;
  o.update(11, g);
  ASSERT_EQ(o.current().size(), 1u);
  EXPECT_EQ(o.current()[0].order, (std::vector<TroopId>{1, 3}));
}

TEST(ClusterOrder, ATroopThatWaitsWhereOneAboveParksMovesUpAheadOfIt) {
  std::vector<GroupInfo> g{troop(1, {-0.8, 0}, {2, 0}, 2.0), troop(2, {0.8, 0}, {-2, 0}, 3.0),
                           troop(3, {0, -0.9}, {0, 2}, 2.0)};
  ClusterOrders o(cp(), ap());
  o.update(10, g);
  ASSERT_EQ(o.current()[0].order, (std::vector<TroopId>{2, 1, 3}));
  // Troop 3 has made way to 1's target and found nowhere else to go: while it
  // only drives there, nothing changes.
  g[2] = troop(3, {1.9, 0.1}, {0, 2}, 2.0, 11);
  g[2].plan_option = PlanOption::make_way;
  for (GroupInfo& x : g) x.tick = 11;
  o.update(11, g);
  EXPECT_EQ(o.current()[0].order, (std::vector<TroopId>{2, 1, 3}));
  // Waiting there, it would wait for good: 1 cannot park round it.
  EXPECT_FALSE(waits_where_parks(g[2], g[0], cp()));
  g[2].plan_option = PlanOption::wait;
  EXPECT_TRUE(waits_where_parks(g[2], g[0], cp()));
  EXPECT_FALSE(waits_where_parks(g[2], g[1], cp()));
  for (GroupInfo& x : g) x.tick = 12;
  o.update(12, g);
  EXPECT_EQ(o.current()[0].order, (std::vector<TroopId>{2, 3, 1}));
  // Gone on out of there, it keeps its new rank (the order is latched).
  g[2] = troop(3, {1.0, 1.0}, {0, 2}, 1.2, 13);
  for (GroupInfo& x : g) x.tick = 13;
  o.update(13, g);
  EXPECT_EQ(o.current()[0].order, (std::vector<TroopId>{2, 3, 1}));
}

// Each stands where the other parks: either order leaves one in the other's
// target area, so the order stays, whatever their options. Deciding on the
// top troop's option (it goes on, so the one below would move up, wait, and
// the first move up again) swapped the two every other tick, for good.
TEST(ClusterOrder, TwoThatStandWhereTheOtherParksKeepTheirOrder) {
  std::vector<GroupInfo> g{troop(1, {-1.9, 0.1}, {2, 0}, 4.0), troop(2, {1.9, 0.1}, {-2, 0}, 4.0)};
  ASSERT_TRUE(stands_where_parks(g[0], g[1], cp()));
  ASSERT_TRUE(stands_where_parks(g[1], g[0], cp()));
  std::map<TroopId, const GroupInfo*> at{{1, &g[0]}, {2, &g[1]}};
  std::vector<TroopId> order{1, 2};
  for (int tick = 0; tick < 4; ++tick) {
    // The top one goes on, the other waits, as their ranks have them.
    for (GroupInfo& x : g)
      x.plan_option = x.troop == order[0] ? PlanOption::go_on : PlanOption::wait;
    ASSERT_TRUE(waits_where_parks(*at.at(order[1]), *at.at(order[0]), cp()));
    raise_blockers(order, at, cp());
    EXPECT_EQ(order, (std::vector<TroopId>{1, 2})) << tick;
  }
}

TEST(ClusterOrder, TheArbiterPublishesEachOrderAsAnArbitrationInRankOrder) {
  std::vector<GroupInfo> g{troop(1, {-0.8, 0}, {2, 0}, 2.0), troop(2, {0.8, 0}, {-2, 0}, 3.0),
                           troop(3, {0, -0.9}, {0, 2}, 2.5)};
  Arbiter arb(cp(), ap());
  // A live troop's sample missing: it holds, and publishes nothing new.
  EXPECT_FALSE(arb.update(10, g, {1, 2, 3, 4}));
  EXPECT_TRUE(arb.current().empty());
  ASSERT_TRUE(arb.update(10, g, {1, 2, 3}));
  ASSERT_EQ(arb.current().size(), 1u);
  const Arbitration& a = arb.current()[0];
  EXPECT_EQ(a.order(), (std::vector<TroopId>{2, 3, 1}));  // by f: 2, 3, 1
  EXPECT_EQ(a.priority, 2u);
  EXPECT_EQ(a.active, 3u);
  EXPECT_EQ(a.standby, (std::vector<TroopId>{1}));
  EXPECT_EQ(a.members(), (std::vector<TroopId>{1, 2, 3}));
  EXPECT_EQ(a.epoch, a.tick + 1);
  EXPECT_EQ(arb.of(1), &a);
  // A live coordinator's order of that cluster stands over the fallback's.
  Arbitration theirs = a;
  theirs.priority = 1;
  theirs.active = 2;
  theirs.standby = {3};
  arb.adopt(theirs);
  ASSERT_NE(arb.of(3), nullptr);
  EXPECT_EQ(arb.of(3)->order(), (std::vector<TroopId>{1, 2, 3}));
  // ...and a fallback that inherits orders carries them on.
  Arbiter heir(cp(), ap());
  heir.inherit(arb.current());
  EXPECT_EQ(heir.current(), arb.current());
}

}  // namespace
}  // namespace shoal
