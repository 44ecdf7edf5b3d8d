// Unit tests of core/method/input_book with a coordinator in the run: in
// lockstep a leader waits for the coordinator's answer to the samples of
// k - 1, takes its Arbitrations, and stops waiting once the simulator has
// declared the coordinator lost (docs/method.md "What stays from two troops",
// "Who arbitrates"; docs/architecture.md "Start and loss").
#include <gtest/gtest.h>

#include <string>

#include "method/arbitration.h"
#include "method/input_book.h"
#include "scenario/scenario_loader.h"
#include "shipped_scenario.h"

namespace shoal {
namespace {

Scenario four_way() {
  return test::shipped_scenario("four-way");
}

// Tick k's inputs for troop 1's leader: its troop's states at k, RunStatus(k)
// and every other leader's GroupInfo(k - 1).
void file_tick(InputBook& book, const Scenario& s, Tick k) {
  for (const TroopSpec& t : s.troops) {
    for (std::size_t i = 0; i < t.robots.size(); ++i) {
      RobotState st;
      st.id = t.robots[i];
      st.troop = t.id;
      st.tick = k;
      st.pose = start_pose(s, t, i);
      if (t.id == 1) book.add(st);
    }
    GroupInfo g;
    g.troop = t.id;
    g.tick = k - 1;
    g.leader = t.robots.front();
    book.add(g);
  }
  book.set_status(k, {});
}

// One cluster's order as the coordinator answers tick 4 with it.
Arbitration order(std::uint32_t cluster, TroopId priority, TroopId active,
                  std::vector<TroopId> standby = {}) {
  Arbitration a;
  a.cluster = cluster;
  a.tick = 3;
  a.epoch = 4;
  a.priority = priority;
  a.active = active;
  a.standby = std::move(standby);
  return a;
}

TEST(InputBook, ALeaderWaitsForALiveCoordinatorsAnswer) {
  const Scenario s = four_way();
  const TroopBrain leader(s, 101);
  InputBook book(s);
  book.set_coordinator(InputBook::Coordinator::live);
  file_tick(book, s, 5);
  EXPECT_FALSE(book.assemble(leader, 5, true));  // no answer for tick 4 yet
  const Arbitration a = order(1, 1, 2, {3, 4});
  book.add_arbitration(4, a);
  EXPECT_FALSE(book.assemble(leader, 5, true));  // its answer may hold more: wait for the mark
  book.add_coordinator_tick(4, 1);
  const auto obs = book.assemble(leader, 5, true);
  ASSERT_TRUE(obs);
  ASSERT_TRUE(obs->arbitrations_prev);
  ASSERT_EQ(obs->arbitrations_prev->size(), 1u);
  EXPECT_EQ(obs->arbitrations_prev->front(), a);
  // Realtime does not wait: without the mark, the leader's fallback decides.
  file_tick(book, s, 6);
  const auto rt = book.assemble(leader, 6, false);
  ASSERT_TRUE(rt);
  EXPECT_FALSE(rt->arbitrations_prev);
}

// The mark and the answers come on two topics: a mark that arrives before
// the answers it counts is not an answer of none.
TEST(InputBook, AMarkAheadOfItsAnswersIsWaitedOn) {
  const Scenario s = four_way();
  const TroopBrain leader(s, 101);
  InputBook book(s);
  book.set_coordinator(InputBook::Coordinator::live);
  file_tick(book, s, 5);
  book.add_coordinator_tick(4, 2);
  EXPECT_FALSE(book.assemble(leader, 5, true));  // it wrote two answers, none is in
  const Arbitration a = order(1, 1, 2), b = order(3, 3, 4);
  book.add_arbitration(4, b);
  EXPECT_FALSE(book.assemble(leader, 5, true));
  book.add_arbitration(4, b);  // a repeat is still one cluster's answer
  EXPECT_FALSE(book.assemble(leader, 5, true));
  book.add_arbitration(4, a);
  const auto obs = book.assemble(leader, 5, true);
  ASSERT_TRUE(obs);
  ASSERT_TRUE(obs->arbitrations_prev);
  ASSERT_EQ(obs->arbitrations_prev->size(), 2u);
  EXPECT_EQ(obs->arbitrations_prev->front(), a);  // in cluster order, whatever came first
  EXPECT_EQ(obs->arbitrations_prev->back(), b);
}

TEST(InputBook, ALostCoordinatorIsNotWaitedForFromTheTickItWasLost) {
  const Scenario s = four_way();
  const TroopBrain leader(s, 101);
  InputBook book(s);
  book.set_coordinator(InputBook::Coordinator::live);
  file_tick(book, s, 7);
  EXPECT_FALSE(book.assemble(leader, 7, true));
  book.set_coordinator(InputBook::Coordinator::lost, 7);
  const auto obs = book.assemble(leader, 7, true);
  ASSERT_TRUE(obs);
  EXPECT_FALSE(obs->arbitrations_prev);  // the fallback decides alone
  // Lost stays lost, whatever a stale RunStatus says afterwards.
  book.set_coordinator(InputBook::Coordinator::live);
  file_tick(book, s, 8);
  EXPECT_TRUE(book.assemble(leader, 8, true));
}

TEST(InputBook, NoCoordinatorNoWait) {
  const Scenario s = four_way();
  const TroopBrain leader(s, 101);
  InputBook book(s);
  file_tick(book, s, 3);
  const auto obs = book.assemble(leader, 3, true);
  ASSERT_TRUE(obs);
  EXPECT_EQ(obs->groups_prev.size(), 3u);
  EXPECT_FALSE(obs->arbitrations_prev);
}

// A troop's leader lost for silence at tick 4 led nobody at 4 (RobotState(4)
// had said it was live): nobody published troop 3's GroupInfo(4), and a
// leader at 5 that waited for it would wait for good. One --lose'd at 4 was
// lost before RobotState(4): its successor led at 4 and published it.
TEST(InputBook, NoLeaderWaitsForTheSampleOfATroopWhoseLeaderFellSilent) {
  const Scenario s = four_way();
  const TroopBrain leader(s, 101);
  const TroopSpec& three = s.troops[2];
  const RobotId lead3 = three.robots.front();
  EXPECT_TRUE(published_at(three, {{lead3, 4}}, {}, 4));        // --lose: the successor leads
  EXPECT_FALSE(published_at(three, {{lead3, 4}}, {lead3}, 4));  // silent: nobody led
  EXPECT_TRUE(published_at(three, {{lead3, 4}}, {lead3}, 5));   // the successor leads from 5
  EXPECT_TRUE(published_at(three, {{three.robots[1], 4}}, {three.robots[1]}, 4));  // a follower
  InputBook book(s);
  for (const TroopSpec& t : s.troops)
    for (std::size_t i = 0; i < t.robots.size(); ++i) {
      RobotState st;
      st.id = t.robots[i];
      st.troop = t.id;
      st.tick = 5;
      st.pose = start_pose(s, t, i);
      if (t.id == 1) book.add(st);
    }
  for (const TroopSpec& t : s.troops) {
    if (t.id == 3) continue;  // troop 3 published nothing at 4
    GroupInfo g;
    g.troop = t.id;
    g.tick = 4;
    g.leader = t.robots.front();
    book.add(g);
  }
  book.set_status(5, {{lead3, 4}});
  EXPECT_FALSE(book.assemble(leader, 5, true));  // as if --lose'd: it waits for troop 3
  book.set_status(5, {{lead3, 4}}, {}, {lead3});
  const auto obs = book.assemble(leader, 5, true);
  ASSERT_TRUE(obs);
  EXPECT_EQ(obs->groups_prev.size(), 2u);  // troops 2 and 4
}

}  // namespace
}  // namespace shoal
