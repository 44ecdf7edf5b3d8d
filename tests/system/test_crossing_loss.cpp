// A robot lost in a two-troop crossing (docs/method.md "Losses in a
// crossing"): the survivors of both troops go on round each other and
// arrive, with no collision. Lockstep in-process runs with --lose, the same
// rules as over DDS (test_loss.cpp shows the two are one recording).
#include <gtest/gtest.h>

#include <string>

#include "run_support.h"

namespace {

void expect_survivors_home(const std::string& scenario, const std::string& lose) {
  const auto r =
      shoal::test::shoal_run({shoal::test::source_path("scenarios/" + scenario + ".yaml"), "--lose",
                              lose, "--in-process"});
  ASSERT_FALSE(r.report.is_null()) << r.output;
  const auto& s = r.report["summary"];
  ASSERT_EQ(s["lost"].size(), 1u) << s.dump();
  EXPECT_EQ(std::to_string(s["lost"][0]["id"].get<int>()) + "@" +
                std::to_string(s["lost"][0]["tick"].get<long>()),
            lose);
  EXPECT_EQ(s["arrived"].get<int>(), s["robots"].get<int>() - 1) << scenario << " " << lose;
  EXPECT_EQ(s["collisions"].get<int>(), 0) << scenario << " " << lose;
  EXPECT_EQ(s["end"], "all_settled") << scenario << " " << lose;
}

}  // namespace

// The priority troop's leader lost before the meeting: its successor sets off
// round the wreck, heading 0.6 rad off the troop's way; the one lobe was
// placed against that heading, in the troop's way, and all six survivors
// stood there to the time limit.
TEST(CrossingLoss, APriorityTroopLedByASuccessorIsGoneRoundAlongItsWay) {
  expect_survivors_home("paper-oblique", "5@85");
}

// The one lobe's sub-leader (troop 1's leader) lost mid-lobe: its followers
// fell back to their formation and drove into the priority troop's way (2 of
// 6 home). The front-most of them leads the lobe on.
TEST(CrossingLoss, ALobeWhoseSubLeaderIsLostGoesOnBehindTheNextOfItsRobots) {
  expect_survivors_home("paper-oblique", "1@245");
}

// Troop 1's leader lost before the split, inside the lobe planned next: a
// follower's flock point passed over the wreck, and it stood beside it in
// the priority troop's way (0 of 11 home).
TEST(CrossingLoss, AFollowerOfALobeGoesRoundATroopMateLostInIt) {
  expect_survivors_home("paper-oblique-6x6", "1@125");
}

// Troop 1's leader lost on the priority troop's line before the split: the
// rear follower, on P's side of the wreck, chose its side of the wreck anew
// each tick from its moving flock point, circled beside it, then passed it on
// P's side and stood nose to nose with a robot of P going round the same
// wreck (3 of 6 survivors home). It passes on the side its lobe leaves P's
// corridor by.
TEST(CrossingLoss, AFollowerPassesAWreckOnTheSideItsLobeLeavesBy) {
  expect_survivors_home("paper-head-on", "1@125");
}

// The priority troop's leader lost before the meeting: the successor's
// formation hangs off another robot, and P's way moved a row over, into the
// lane laid clear of P's corridor as it was at the split. The two troops
// closed to a few centimetres, where neither can commit a move (0 of 11
// home). The lane moves out before P comes up.
TEST(CrossingLoss, ALaneMovesOutOfThePriorityTroopsWayAsItGoesNow) {
  expect_survivors_home("paper-oblique-6x6", "7@125");
}

// The priority troop's leader lost near its goal: in the reunion that
// followed, a robot flocked behind a set leader that had arrived, and stood
// 6 cm short of its own goal for good. It goes home instead.
TEST(CrossingLoss, TheFlockersOfASetLeaderThatHasArrivedGoHome) {
  expect_survivors_home("paper-oblique-6x6", "7@425");
}

// A follower of one lobe lost as the troop goes aside to let the priority
// troop pass from behind: its troop-mate flocking behind the same
// sub-leader went round the wreck on its circle and kept circling it, since
// the wreck stays a little ahead of a robot that circles it, and it stood
// nose to nose with a robot of P on P's side of the wreck (0 of 6 survivors
// home). It leaves the circle once its way on draws away from the wreck.
TEST(CrossingLoss, AFollowerThatGoesRoundAWreckLeavesItsCircleForItsWayOn) {
  expect_survivors_home("paper-same-direction", "2@100");
}
