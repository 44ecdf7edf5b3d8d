// Unit tests of a leader's succession (docs/method.md "Succession"): the new
// leader goes on from its predecessor's last LocalInfo and GroupInfo, waited
// for when the troop published them at k - 1, and takes the troop's rank and
// every cluster's order over from the GroupInfo's echo.
#include <gtest/gtest.h>

#include <string>

#include "method/input_book.h"
#include "scenario/scenario_loader.h"
#include "shipped_scenario.h"

namespace shoal {
namespace {

Scenario four_way() {
  return test::shipped_scenario("four-way");
}

// Troop 3's states at k (its leader 301 lost from `lost` on) into `book`.
void file_states(InputBook& book, const Scenario& s, Tick k, bool lost) {
  const TroopSpec& t = s.troops[2];
  for (std::size_t i = 0; i < t.robots.size(); ++i) {
    RobotState st;
    st.id = t.robots[i];
    st.troop = t.id;
    st.tick = k;
    st.pose = start_pose(s, t, i);
    st.lost = lost && i == 0;
    book.add(st);
  }
}

// Troop `troop`'s GroupInfo(k), standing at its start (far from the others:
// no claims conflict).
GroupInfo sample(const Scenario& s, TroopId troop, Tick k) {
  const TroopSpec& t = *s.troop(troop);
  GroupInfo g;
  g.troop = troop;
  g.tick = k;
  g.leader = t.robots.front();
  for (std::size_t i = 0; i < t.robots.size(); ++i)
    g.hull.push_back({t.robots[i], start_pose(s, t, i)});
  g.target = t.start.position();
  return g;
}

// 301's LocalInfo(k), the plan troop 3 acts on at k + 1.
LocalInfo plan_of_301(Tick k) {
  LocalInfo l;
  l.troop = 3;
  l.tick = k;
  l.leader = 301;
  return l;
}

// 302 follows 301 at tick 4; 301 is lost at 5.
struct Heir {
  explicit Heir(const Scenario& s) : brain(s, 302), book(s) {
    InputBook first(s);
    file_states(first, s, 4, false);
    first.set_status(4, {});
    const auto obs = first.assemble(brain, 4, false);
    brain.step(*obs);
    file_states(book, s, 5, true);
    for (TroopId t : {1, 2, 4}) book.add(sample(s, t, 4));
  }
  TroopBrain brain;
  InputBook book;
};

TEST(Succession, TheNewLeaderWaitsForItsPredecessorsLastSamplesWhenItSentThem) {
  const Scenario s = four_way();
  Heir h(s);
  h.book.set_status(5, {{301, 5}});                 // --lose'd at 5: 301 led at 4
  EXPECT_FALSE(h.book.assemble(h.brain, 5, true));  // neither LocalInfo(4) nor GroupInfo(4)
  h.book.add(plan_of_301(4));
  EXPECT_FALSE(h.book.assemble(h.brain, 5, true));  // its GroupInfo(4) still missing
  GroupInfo echo = sample(s, 3, 4);
  echo.plan_rank = 3;
  h.book.add(echo);
  const auto obs = h.book.assemble(h.brain, 5, true);
  ASSERT_TRUE(obs);
  ASSERT_TRUE(obs->local_prev);
  EXPECT_EQ(obs->local_prev->tick, 4u);
  ASSERT_TRUE(obs->own_prev);
  EXPECT_EQ(obs->own_prev->plan_rank, 3u);
  EXPECT_EQ(obs->groups_prev.size(), 3u);  // the others', not its own
}

TEST(Succession, APredecessorThatFellSilentIsNotWaitedForAndItsNewestSamplesStandIn) {
  const Scenario s = four_way();
  Heir h(s);
  // Silent at 4: nobody led troop 3 at 4, so nothing of troop 3 is stamped 4.
  h.book.set_status(5, {{301, 4}}, {}, {301});
  h.book.add(plan_of_301(3));
  h.book.add(sample(s, 3, 3));
  const auto obs = h.book.assemble(h.brain, 5, true);
  ASSERT_TRUE(obs);
  ASSERT_TRUE(obs->local_prev);
  EXPECT_EQ(obs->local_prev->tick, 3u);
  ASSERT_TRUE(obs->own_prev);
  EXPECT_EQ(obs->own_prev->tick, 3u);
}

// Every other leader's fallback holds the cluster formed at 10 in the order
// 1, 3, 2, 4; the successor, whose Arbiter never saw it form, agrees with
// them from its first tick, and publishes troop 3's rank in it.
TEST(Succession, TheNewLeaderTakesTheRankAndEveryOrderOverFromTheEcho) {
  const Scenario s = four_way();
  for (const bool echoed : {true, false}) {
    SCOPED_TRACE(echoed ? "with the echo" : "without it");
    Heir h(s);
    h.book.set_status(5, {{301, 5}});
    h.book.add(plan_of_301(4));
    GroupInfo echo = sample(s, 3, 4);
    echo.plan_rank = 2;
    if (echoed) echo.orders = {{1, 2, 4, {1, 3, 2, 4}}};
    h.book.add(echo);
    const auto obs = h.book.assemble(h.brain, 5, true);
    ASSERT_TRUE(obs);
    const Decision d = h.brain.step(*obs);
    ASSERT_TRUE(d.group);
    ASSERT_TRUE(h.brain.arbitrations());
    if (!echoed) {
      // Alone on samples that conflict nowhere, it would rank nobody.
      EXPECT_TRUE(h.brain.arbitrations()->empty());
      EXPECT_EQ(d.group->plan_rank, 0u);
      continue;
    }
    ASSERT_EQ(h.brain.arbitrations()->size(), 1u);
    EXPECT_EQ(h.brain.arbitrations()->front().order(), (std::vector<TroopId>{1, 3, 2, 4}));
    EXPECT_EQ(d.group->plan_rank, 2u);
    ASSERT_EQ(d.group->orders.size(), 1u);
    EXPECT_EQ(d.group->orders.front().last_conflict, 4u);  // no conflict at 4 to renew it
  }
}

}  // namespace
}  // namespace shoal
