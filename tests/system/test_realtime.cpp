// The same scenario in realtime mode at 20 Hz.
#include <gtest/gtest.h>

#include "run_support.h"

TEST(Realtime, TwentyHertzArrivesWithoutCollisionAtTheRate) {
  const auto r = shoal::test::shoal_run(
      {shoal::test::source_path("scenarios/one-troop.yaml"), "--mode", "realtime", "--rate", "20"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto& s = r.report["summary"];
  EXPECT_TRUE(s["all_arrived"].get<bool>());
  EXPECT_EQ(s["collisions"].get<int>(), 0);
  EXPECT_EQ(r.report["mode"], "realtime");
  const auto& w = r.report["wall_clock"];
  EXPECT_EQ(w["target_rate_hz"].get<double>(), 20.0);
  EXPECT_NEAR(w["ticks_per_second"].get<double>(), 20.0, 1.0);  // within 5 %
  ASSERT_TRUE(w.contains("held_commands"));
  ASSERT_TRUE(w.contains("late_commands"));
  // Held commands are a minority: the loop keeps up.
  EXPECT_LT(w["held_commands"].get<double>(), 0.05 * w["commands_expected"].get<double>());
}
