// Two runs on one DDS domain: every partition of a run is under shoal/<run>/,
// so two swarms started at once never hear each other, and a process told no
// run refuses to guess between several.
#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <string>

#include "child_process.h"
#include "run_support.h"
#include "test_domain.h"

namespace {

using shoal::test::report_difference;
using shoal::test::RunResult;
using shoal::test::shoal_run;
using shoal::test::source_path;

TEST(TwoRuns, TwoScenariosOnOneDomainAtOnceAreEachTheirOwnInProcessRun) {
  const std::string head_on = source_path("scenarios/paper-head-on.yaml");
  const std::string four_way = source_path("scenarios/four-way.yaml");
  auto a = std::async(std::launch::async, [&] { return shoal_run({head_on}); });
  auto b = std::async(std::launch::async, [&] { return shoal_run({four_way}); });
  const RunResult ra = a.get(), rb = b.get();
  ASSERT_EQ(ra.exit_code, 0) << ra.output;
  ASSERT_EQ(rb.exit_code, 0) << rb.output;
  ASSERT_NE(ra.report["meta"]["run_id"], rb.report["meta"]["run_id"]);

  const RunResult ia = shoal_run({head_on, "--in-process"});
  const RunResult ib = shoal_run({four_way, "--in-process"});
  ASSERT_EQ(ia.exit_code, 0) << ia.output;
  ASSERT_EQ(ib.exit_code, 0) << ib.output;
  EXPECT_EQ(report_difference(ra.report, ia.report), "");
  EXPECT_EQ(report_difference(rb.report, ib.report), "");
  EXPECT_EQ(ra.report["recording_digest"], ia.report["recording_digest"]);
  EXPECT_EQ(rb.report["recording_digest"], ib.report["recording_digest"]);
  EXPECT_EQ(ra.report["summary"]["robots"].get<int>(), 7);
  EXPECT_GT(rb.report["summary"]["robots"].get<int>(), 7);
}

TEST(TwoRuns, AnAgentToldNoRunRefusesToGuessAndNamesTheRuns) {
  const std::string bin = SHOAL_BINARY_DIR;
  const std::string domain = std::to_string(shoal::test::test_domain_id());
  const std::string dir = testing::TempDir();
  const auto sim = [&](const std::string& run, const std::string& scenario) {
    return std::make_unique<shoal::ChildProcess>(
        "shoal-sim",
        std::vector<std::string>{bin + "/shoal-sim", "--scenario", source_path(scenario),
                                 "--domain", domain, "--run", run, "--out",
                                 dir + "/two-runs-" + run, "--ready-timeout", "60"},
        dir + "/two-runs-" + run + ".log");
  };
  auto alpha = sim("alpha", "scenarios/one-troop.yaml");
  auto beta = sim("beta", "scenarios/paper-head-on.yaml");
  const std::string log = dir + "/two-runs-agent.log";
  shoal::ChildProcess agent(
      "shoal-agent",
      {bin + "/shoal-agent", "--robot", "1", "--domain", domain, "--scenario-wait", "30"}, log);
  ASSERT_TRUE(agent.wait_for(60)) << "the agent neither joined nor refused";
  EXPECT_EQ(agent.exit_code(), 2);
  const std::string said = shoal::test::read_file(log);
  EXPECT_NE(said.find("2 runs: alpha (scenario one-troop), beta (scenario paper-head-on)"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("--run"), std::string::npos) << said;

  // Told its run, it joins that one: robot 1 of one-troop says Ready to alpha,
  // which then waits for the others only.
  const std::string joined = dir + "/two-runs-joined.log";
  shoal::ChildProcess told("shoal-agent",
                           {bin + "/shoal-agent", "--robot", "1", "--domain", domain, "--run",
                            "alpha", "--scenario-wait", "30"},
                           joined);
  EXPECT_TRUE(shoal::test::wait_for(
      [&] { return shoal::test::read_file(joined).find("run alpha") != std::string::npos; },
      std::chrono::seconds(30), std::chrono::milliseconds(100)))
      << shoal::test::read_file(joined);
  told.terminate(5);
  alpha->terminate(5);
  beta->terminate(5);
}

}  // namespace
