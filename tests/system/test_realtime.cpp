// The same scenario in realtime mode at 20 Hz: it arrives without a
// collision and reports its wall clock. How close the loop keeps to the rate
// is a timing claim, measured by `make bench` against a ping-pong baseline
// in the same run (bench/run.sh, "(a) realtime loop"), not asserted here.
#include <gtest/gtest.h>

#include "run_support.h"

TEST(Realtime, TwentyHertzArrivesWithoutCollisionAndReportsItsClock) {
  const auto r = shoal::test::shoal_run(
      {shoal::test::source_path("scenarios/one-troop.yaml"), "--mode", "realtime", "--rate", "20"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto& s = r.report["summary"];
  EXPECT_TRUE(s["all_arrived"].get<bool>());
  EXPECT_EQ(s["collisions"].get<int>(), 0);
  EXPECT_EQ(r.report["mode"], "realtime");
  const auto& w = r.report["wall_clock"];
  EXPECT_EQ(w["target_rate_hz"].get<double>(), 20.0);
  EXPECT_GT(w["ticks_per_second"].get<double>(), 0.0);
  ASSERT_TRUE(w.contains("held_commands"));
  ASSERT_TRUE(w.contains("late_commands"));
  EXPECT_GT(w["commands_expected"].get<double>(), 0.0);
  EXPECT_GE(w["held_commands"].get<double>(), 0.0);
  EXPECT_LE(w["held_commands"].get<double>(), w["commands_expected"].get<double>());
}
