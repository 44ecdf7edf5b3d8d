// kill -9 of the non-priority troop's leader while its troop is split round the
// priority troop (paper-head-on, 8 s in): the wreck stands in the priority
// troop's way, which turns it into the other lobe; that lobe moves on out of
// the way (docs/method.md "A lobe in the way moves on") and every survivor
// arrives.
#include <gtest/gtest.h>

#include "run_support.h"

TEST(LeaderKill, KillNineOfALeaderMidSplitLosesOnlyThatRobotAndTheOthersArrive) {
  const auto r = shoal::test::shoal_run({"paper-head-on", "--kill", "1@8", "--loss-timeout", "2"});
  EXPECT_EQ(r.exit_code, 1) << r.output;  // a robot did not arrive: a failure, not a crash
  ASSERT_FALSE(r.report.is_null()) << r.output;
  const auto& s = r.report["summary"];
  EXPECT_EQ(s["collisions"].get<int>(), 0) << s.dump();
  EXPECT_EQ(s["end"], "all_settled") << s.dump();
  ASSERT_EQ(s["lost"].size(), 1u) << s.dump();
  EXPECT_EQ(s["lost"][0]["id"].get<int>(), 1);
  EXPECT_GE(s["lost"][0]["tick"].get<long>(), 160);  // killed at 8 s of the run's clock
  EXPECT_EQ(s["arrived"].get<int>(), 6) << s.dump();
  // Killed mid-split: the troop had split before the kill.
  const auto& t1 = r.report["troops"][0];
  ASSERT_FALSE(t1["bypasses"].empty()) << t1.dump();
  EXPECT_LT(t1["bypasses"][0]["split_tick"].get<long>(), 160);
}
