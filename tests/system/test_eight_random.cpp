// Issue 4: eight-random (eight troops of three, seeded random starts and
// targets) over DDS with the coordinator, each seed that passes. Its own
// executable, run serially: two of these at once (20 processes in lockstep
// on 2 cores) took 590 s each instead of 40.
#include <gtest/gtest.h>

#include <string>

#include "coordinator_checks.h"
#include "run_support.h"

using shoal::test::expect_all_arrived_safely;
using shoal::test::has_coordinator_process;
using shoal::test::shoal_run;
using shoal::test::source_path;
using shoal::test::without_decided_by;

namespace {

// Eight troops of three, seeded random starts and targets: several troops
// start where another is to end, and troops park on others' ways. One process
// per troop, the coordinator in its own; the in-process run without it (the
// leaders' fallback) moves the same way. (six-ring does not pass yet.)
class EightRandom : public ::testing::TestWithParam<int> {};

TEST_P(EightRandom, EndsWithEveryRobotHomeAndNoContact) {
  const std::string file = source_path("scenarios/eight-random.yaml");
  const std::string seed = std::to_string(GetParam());
  const auto r = shoal_run({file, "--seed", seed, "--agent-per-troop", "--quiet"});
  ASSERT_FALSE(r.report.is_null()) << r.output;
  EXPECT_TRUE(has_coordinator_process(r.report));
  expect_all_arrived_safely(r);
  const auto& arbs = r.report["arbitrations"];
  ASSERT_GE(arbs.size(), 3u);
  for (const auto& a : arbs) EXPECT_EQ(a["decided_by"], "coordinator");
  const auto in = shoal_run({file, "--seed", seed, "--in-process", "--no-coordinator", "--quiet"});
  ASSERT_FALSE(in.report.is_null()) << in.output;
  EXPECT_EQ(without_decided_by(in.report["arbitrations"]), without_decided_by(arbs));
  EXPECT_EQ(shoal::test::read_file(in.dir + "/recording.csv"),
            shoal::test::read_file(r.dir + "/recording.csv"));
}

INSTANTIATE_TEST_SUITE_P(Swarm, EightRandom, ::testing::Values(1, 2, 3),
                         [](const auto& p) { return "seed" + std::to_string(p.param); });

}  // namespace
