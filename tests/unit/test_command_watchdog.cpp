// The simulator's command watchdog: a robot whose newest command is older
// than the limit is stopped, and drives again on a fresh one; each stop is an
// episode that ends rejoined, lost or with the run.
#include <gtest/gtest.h>

#include "command_watchdog.h"

namespace shoal {
namespace {

// 0.25 s at 20 Hz: a command 5 ticks old still drives, 6 ticks old does not.
TEST(CommandWatchdog, StopsARobotWhoseNewestCommandIsOlderThanTheLimit) {
  CommandWatchdog w(0.25, 0.05);
  EXPECT_TRUE(w.allows(7, 10, Tick{10}));
  EXPECT_TRUE(w.allows(7, 15, Tick{10}));
  EXPECT_FALSE(w.allows(7, 16, Tick{10}));
  EXPECT_FALSE(w.allows(7, 17, Tick{10}));
  EXPECT_EQ(w.stops(), 1u);
  EXPECT_EQ(w.stopped_ticks(), 2u);
}

TEST(CommandWatchdog, AFreshCommandEndsTheStopAsRejoined) {
  CommandWatchdog w(0.25, 0.05);
  EXPECT_FALSE(w.allows(3, 30, Tick{20}));
  EXPECT_FALSE(w.allows(3, 31, Tick{20}));
  EXPECT_TRUE(w.allows(3, 32, Tick{31}));  // 1 tick old: fresh
  w.run_over(40);
  const auto r = w.report();
  ASSERT_EQ(r["robots"]["3"]["episodes"].size(), 1u) << r.dump();
  const auto& e = r["robots"]["3"]["episodes"][0];
  EXPECT_EQ(e["from_tick"], 30);
  EXPECT_EQ(e["to_tick"], 32);
  EXPECT_EQ(e["outcome"], "rejoined");
  EXPECT_EQ(r["robots"]["3"]["stopped_ticks"], 2);
}

TEST(CommandWatchdog, AStopThatEndsInALossSaysSoAndTheRunOverLeavesItAlone) {
  CommandWatchdog w(0.25, 0.05);
  for (Tick k = 50; k < 60; ++k) EXPECT_FALSE(w.allows(9, k, Tick{40}));
  w.lost(9, 60);
  w.run_over(80);
  const auto r = w.report();
  const auto& e = r["robots"]["9"]["episodes"];
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0]["from_tick"], 50);
  EXPECT_EQ(e[0]["to_tick"], 60);
  EXPECT_EQ(e[0]["outcome"], "lost");
}

TEST(CommandWatchdog, AStopInCourseWhenTheRunEndsEndsWithTheRun) {
  CommandWatchdog w(0.1, 0.05);
  EXPECT_FALSE(w.allows(2, 10, Tick{5}));
  w.run_over(12);
  const auto r = w.report();
  const auto& e = r["robots"]["2"]["episodes"];
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0]["outcome"], "run_over");
  EXPECT_EQ(e[0]["to_tick"], 12);
}

// No command at all counts from before tick 0: the first ticks, while the
// agents answer, are not a stop; a robot never heard from is, past the limit.
TEST(CommandWatchdog, ARobotNeverHeardFromIsStoppedOnlyPastTheLimit) {
  CommandWatchdog w(0.25, 0.05);
  EXPECT_TRUE(w.allows(1, 0, std::nullopt));
  EXPECT_TRUE(w.allows(1, 4, std::nullopt));
  EXPECT_FALSE(w.allows(1, 5, std::nullopt));
  EXPECT_EQ(w.stops(), 1u);
}

TEST(CommandWatchdog, TwoStopsOfOneRobotAreTwoEpisodes) {
  CommandWatchdog w(0.25, 0.05);
  EXPECT_FALSE(w.allows(4, 10, Tick{0}));
  EXPECT_TRUE(w.allows(4, 11, Tick{11}));
  EXPECT_FALSE(w.allows(4, 20, Tick{11}));
  EXPECT_TRUE(w.allows(4, 21, Tick{21}));
  const auto r = w.report();
  EXPECT_EQ(r["stops"], 2);
  EXPECT_EQ(r["robots"]["4"]["stops"], 2);
  EXPECT_EQ(r["robots"]["4"]["episodes"][1]["from_tick"], 20);
}

TEST(CommandWatchdog, TheLimitMustLieBetweenZeroAndTheLossTimeout) {
  EXPECT_EQ(watchdog_range_error("s.yaml", 0.25, 3), "");
  const std::string e = watchdog_range_error("s.yaml", 3, 3);
  EXPECT_NE(e.find("s.yaml: command_watchdog: 3 s"), std::string::npos) << e;
  EXPECT_NE(e.find("(0, 3)"), std::string::npos) << e;
  EXPECT_NE(watchdog_range_error("s.yaml", 0, 3), "");
}

}  // namespace
}  // namespace shoal
