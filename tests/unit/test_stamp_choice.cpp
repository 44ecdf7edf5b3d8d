// The coordinator's choice of the stamp it answers next: in order when each
// is complete; in realtime, past a stamp that lacks a troop's GroupInfo once
// a newer one is complete.
#include <gtest/gtest.h>

#include "stamp_choice.h"

namespace shoal {
namespace {

StampChoiceInput input(std::map<Tick, std::set<TroopId>> heard, Tick next, bool realtime) {
  Tick newest = heard.empty() ? 0 : heard.rbegin()->first;
  return {std::move(heard), next, newest, realtime, [](Tick) {
            return std::vector<TroopId>{1, 2, 3};
          }};
}

TEST(StampChoice, ACompleteNextStampIsAnsweredInOrder) {
  EXPECT_EQ(stamp_to_arbitrate(input({{10, {1, 2, 3}}, {11, {1, 2, 3}}}, 10, true)), Tick{10});
  EXPECT_EQ(stamp_to_arbitrate(input({{10, {1, 2, 3}}, {11, {1, 2, 3}}}, 10, false)), Tick{10});
}

// The stuck case: troop 3's GroupInfo of 10 never came (its leader skipped
// the tick); 12 is complete. Before, the coordinator held on 10 for good.
TEST(StampChoice, RealtimeSkipsAStampItCanNoLongerCompleteForTheNewestCompleteOne) {
  const auto in = input({{10, {1, 2}}, {11, {1, 2, 3}}, {12, {1, 2, 3}}, {13, {1}}}, 10, true);
  EXPECT_EQ(stamp_to_arbitrate(in), Tick{12});
}

TEST(StampChoice, RealtimeWaitsWhileNoLaterStampIsComplete) {
  EXPECT_EQ(stamp_to_arbitrate(input({{10, {1, 2}}, {11, {2, 3}}}, 10, true)), std::nullopt);
}

// Lockstep leaders wait for every answer: every stamp comes complete in turn.
TEST(StampChoice, LockstepNeverSkips) {
  EXPECT_EQ(stamp_to_arbitrate(input({{10, {1, 2}}, {11, {1, 2, 3}}}, 10, false)), std::nullopt);
}

// Who is lost at a stamp is known from its RunStatus on: not before.
TEST(StampChoice, AStampNewerThanTheNewestRunStatusIsNotComplete) {
  auto in = input({{10, {1, 2}}, {11, {1, 2, 3}}}, 10, true);
  in.status_tick = 10;
  EXPECT_EQ(stamp_to_arbitrate(in), std::nullopt);
}

// A troop lost at a stamp is not waited for.
TEST(StampChoice, ALostTroopIsNotWaitedFor) {
  auto in = input({{10, {1, 2}}}, 10, false);
  in.live = [](Tick) { return std::vector<TroopId>{1, 2}; };
  EXPECT_EQ(stamp_to_arbitrate(in), Tick{10});
}

}  // namespace
}  // namespace shoal
