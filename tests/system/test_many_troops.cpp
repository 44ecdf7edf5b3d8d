// six-ring (six troops crossing the centre of a ring) and eight-random (eight
// troops of three, seeded random starts and targets) over DDS with the
// coordinator, on eight-random's first three seeds (the sweep runs 1-100
// in-process and counts how often they fail). Their own executable, run
// serially: two of these at once (20 processes in lockstep on 2 cores) took 590 s each instead
// of 40.
#include <gtest/gtest.h>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "coordinator_checks.h"
#include "run_support.h"

using shoal::test::expect_all_arrived_safely;
using shoal::test::has_coordinator_process;
using shoal::test::shoal_run;
using shoal::test::source_path;
using shoal::test::without_decided_by;

namespace {

struct ManyTroopCase {
  std::string scenario;
  std::optional<int> seed;  ///< the scenario's own seed when unset
};

std::string case_name(const ManyTroopCase& c) {
  std::string n = c.scenario + (c.seed ? "_seed" + std::to_string(*c.seed) : "");
  for (char& ch : n)
    if (ch == '-') ch = '_';
  return n;
}

void PrintTo(const ManyTroopCase& c, std::ostream* os) {
  *os << case_name(c);
}

// One process per troop, the coordinator in its own; the in-process run
// without it (the leaders' fallback) moves the same way. eight-random: ways
// that cross in the middle of the arena, troops waiting outside higher ones'
// ways and going round troops that stand; six-ring: three head-on pairs
// through one centre.
class ManyTroops : public ::testing::TestWithParam<ManyTroopCase> {};

TEST_P(ManyTroops, EndWithEveryRobotHomeAndNoContact) {
  const ManyTroopCase& c = GetParam();
  std::vector<std::string> args = {source_path("scenarios/" + c.scenario + ".yaml")};
  if (c.seed) args.insert(args.end(), {"--seed", std::to_string(*c.seed)});
  auto dds = args;
  dds.insert(dds.end(), {"--agent-per-troop", "--quiet"});
  const auto r = shoal_run(dds);
  ASSERT_FALSE(r.report.is_null()) << r.output;
  EXPECT_TRUE(has_coordinator_process(r.report));
  expect_all_arrived_safely(r);
  const auto& arbs = r.report["arbitrations"];
  ASSERT_GE(arbs.size(), 3u);
  for (const auto& a : arbs) EXPECT_EQ(a["decided_by"], "coordinator");
  auto fallback = args;
  fallback.insert(fallback.end(), {"--in-process", "--no-coordinator", "--quiet"});
  const auto in = shoal_run(fallback);
  ASSERT_FALSE(in.report.is_null()) << in.output;
  EXPECT_EQ(without_decided_by(in.report["arbitrations"]), without_decided_by(arbs));
  EXPECT_EQ(shoal::test::recording_difference(in.dir, r.dir), "");
}

INSTANTIATE_TEST_SUITE_P(Swarm, ManyTroops,
                         ::testing::Values(ManyTroopCase{"six-ring", std::nullopt},
                                           ManyTroopCase{"eight-random", 1},
                                           ManyTroopCase{"eight-random", 2},
                                           ManyTroopCase{"eight-random", 3}),
                         [](const auto& p) { return case_name(p.param); });

}  // namespace
