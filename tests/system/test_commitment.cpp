// Commitment (docs/method.md "Commitment") in a whole run: two troops that
// meet at 15 degrees, where the commit rule holds one of them still for some
// ticks. Both promises hold at every tick, no two robots of the two troops
// come near contact, and the run over DDS processes (the intent, the
// committed claim and the stand-still flag on the wire) moves every robot
// exactly as in-process.
#include <gtest/gtest.h>

#include "run_support.h"

using shoal::test::shoal_run;
using shoal::test::source_path;

TEST(Commitment, ATroopHeldByTheRuleStandsAndEveryPromiseHolds) {
  const std::string file = source_path("tests/system/scenarios/commit-shallow-crossing.yaml");
  const auto in = shoal_run({file, "--in-process", "--quiet"});
  ASSERT_EQ(in.exit_code, 0) << in.output;
  const auto& sm = in.report["summary"];
  EXPECT_TRUE(sm["all_arrived"].get<bool>()) << sm;
  EXPECT_EQ(sm["collisions"], 0) << sm;
  // The rule had work to do, and kept its promises while doing it.
  EXPECT_GT(sm["held_ticks"].get<long>(), 0) << sm;
  EXPECT_GT(sm["claims"]["judged"].get<long>(), 1000) << sm;
  EXPECT_EQ(sm["claim_violations"], 0) << sm;
  // Live robots of two troops keep more than 2 r: their claims are r deep.
  EXPECT_GT(sm["min_distance_inter_troop"].get<double>(), 2 * 0.037) << sm;

  const auto dds = shoal_run({file, "--quiet"});  // one process per robot, lockstep
  ASSERT_EQ(dds.exit_code, 0) << dds.output;
  EXPECT_EQ(dds.report["recording_digest"], in.report["recording_digest"]);
  EXPECT_EQ(dds.report["summary"]["held_ticks"], sm["held_ticks"]);
  EXPECT_EQ(dds.report["summary"]["claims"], sm["claims"]);
}
