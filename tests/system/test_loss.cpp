// kill -9 of one follower's agent: the run ends, that robot is lost, the others arrive.
#include <gtest/gtest.h>

#include "run_support.h"

TEST(Loss, KillNineOfOneFollowerIsReportedLostAndTheOthersArrive) {
  const auto r = shoal::test::shoal_run({shoal::test::source_path("scenarios/one-troop.yaml"),
                                         "--kill", "4@1.0", "--loss-timeout", "2"});
  // A robot that did not arrive makes the run a failure, but not a crash.
  EXPECT_EQ(r.exit_code, 1) << r.output;
  ASSERT_FALSE(r.report.is_null()) << r.output;
  const auto& s = r.report["summary"];
  EXPECT_FALSE(s["all_arrived"].get<bool>());
  EXPECT_EQ(s["arrived"].get<int>(), 6);
  EXPECT_EQ(s["collisions"].get<int>(), 0);
  EXPECT_EQ(s["end"], "all_settled");
  ASSERT_EQ(s["lost"].size(), 1u);
  EXPECT_EQ(s["lost"][0]["id"].get<int>(), 4);
  const long lost_tick = s["lost"][0]["tick"].get<long>();
  EXPECT_GE(lost_tick, 20);  // killed at 1.0 s of the run's clock (tick 20), not before
  for (const auto& b : r.report["robots"]) {
    if (b["id"].get<int>() == 4) {
      EXPECT_TRUE(b["lost"].get<bool>());
      EXPECT_EQ(b["lost_tick"].get<long>(), lost_tick);
      EXPECT_FALSE(b["arrived"].get<bool>());
    } else {
      EXPECT_TRUE(b["arrived"].get<bool>()) << b.dump();
    }
  }
}
