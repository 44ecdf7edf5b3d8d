// Lockstep runs are a pure function of the scenario.
#include <gtest/gtest.h>

#include "run_support.h"

using shoal::test::shared_run;
using shoal::test::shoal_run;
using shoal::test::source_path;

TEST(Determinism, TwoLockstepRunsGiveIdenticalReportsAndRecordings) {
  // The plain run the other one-troop tests share, and one of this test's own.
  const auto a = shared_run({source_path("scenarios/one-troop.yaml")});
  const auto b = shoal_run({source_path("scenarios/one-troop.yaml")});
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(a.report["recording_digest"], b.report["recording_digest"]);
  EXPECT_EQ(shoal::test::report_difference(a.report, b.report), "");
  EXPECT_EQ(shoal::test::recording_difference(a.dir, b.dir), "");
  // What is left out differs between runs: the two runs really were two.
  EXPECT_NE(a.report["meta"]["simulator"]["pid"], b.report["meta"]["simulator"]["pid"]);
}

TEST(Determinism, DelayingOneRobotsInputByOneTickChangesTheDigest) {
  const auto plain = shared_run({source_path("scenarios/one-troop.yaml")});
  const auto delayed =
      shoal_run({source_path("scenarios/one-troop.yaml"), "--tracking-delay", "3=1"});
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  ASSERT_FALSE(delayed.report.is_null()) << delayed.output;
  EXPECT_NE(plain.report["recording_digest"], delayed.report["recording_digest"]);
  // and the delay is a small perturbation: the troop still gets there.
  EXPECT_TRUE(delayed.report["summary"]["all_arrived"].get<bool>()) << delayed.output;
}
