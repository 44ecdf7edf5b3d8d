// Discovery through a Fast DDS Discovery Server (`shoal run --discovery server`):
// the server outlives a whole run of Shoal's processes (Debian's 2.9 server
// segfaulted on the XTypes announcements Shoal's types made), and the run is
// the same, bit for bit, as with simple discovery.
#include <gtest/gtest.h>

#include <filesystem>

#include "run_support.h"

using shoal::test::shoal_run;

TEST(Discovery, ARunThroughTheDiscoveryServerIsTheSameRunAndTheServerSurvivesIt) {
  const std::string scenario = shoal::test::source_path("scenarios/one-troop.yaml");
  const auto server = shoal_run({scenario, "--discovery", "server"});
  // Exit 0 includes "the server was still running when the run ended".
  ASSERT_EQ(server.exit_code, 0) << server.output;
  ASSERT_FALSE(server.report.is_null()) << server.output;
  EXPECT_TRUE(std::filesystem::exists(server.dir + "/discovery-server.log"));
  EXPECT_TRUE(server.report["summary"]["all_arrived"].get<bool>());
  EXPECT_EQ(server.report["summary"]["collisions"].get<int>(), 0);
  EXPECT_EQ(server.report["meta"]["processes"].size(), 7u);

  // The default discovery, auto, is simple discovery for a run of fewer than 48
  // agent processes (comm/participant.h kServerFromProcesses): the plain run
  // the other one-troop tests share.
  const auto simple = shoal::test::shared_run({scenario});
  ASSERT_EQ(simple.exit_code, 0) << simple.output;
  EXPECT_FALSE(std::filesystem::exists(simple.dir + "/discovery-server.log"));
  EXPECT_EQ(server.report["recording_digest"], simple.report["recording_digest"]);
}

TEST(Discovery, AnUnknownModeIsRefusedWithWhatIsExpected) {
  const auto r = shoal::test::shoal_cmd({"run", "one-troop", "--discovery", "multicast"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--discovery"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("simple"), std::string::npos) << r.output;
}
