// 98 robots, one agent process each (99 processes with the simulator, plus the
// coordinator and the Discovery Server that `--discovery auto` starts from 48
// agent processes on), in lockstep on bench/scenarios/lanes-98.yaml: 14 troops
// of 7 on parallel lanes. What start-up at that size needs (wiring.h, the
// profiles' socket buffers) is checked by outcomes: every robot arrives, none
// collides, none is lost, and each one ran in a process of its own.
#include <gtest/gtest.h>

#include <set>

#include "run_support.h"

TEST(HundredProcesses, NinetyEightRobotProcessesStartAndEveryRobotArrives) {
  // A generous start-up limit: the test is about starting at all, and a
  // shared CI machine may be slow at it.
  const auto r = shoal::test::shoal_run(
      {shoal::test::source_path("bench/scenarios/lanes-98.yaml"), "--ready-timeout", "300"});
  ASSERT_FALSE(r.report.is_null()) << r.output;
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto& s = r.report["summary"];
  EXPECT_EQ(s["robots"].get<int>(), 98);
  EXPECT_EQ(s["arrived"].get<int>(), 98) << s.dump();
  EXPECT_EQ(s["collisions"].get<int>(), 0) << s.dump();
  EXPECT_TRUE(s["lost"].empty()) << s.dump();
  std::set<long> pids;
  for (const auto& [id, p] : r.report["meta"]["robots"].items()) pids.insert(p["pid"].get<long>());
  EXPECT_EQ(pids.size(), 98u);
}
