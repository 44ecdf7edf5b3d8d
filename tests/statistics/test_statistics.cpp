// `shoal run --statistics` as Fast DDS Monitor sees it: a plain Fast DDS
// program (shoal-test-statistics-reader) reads the six statistics topics the
// run's processes publish, their physical data, and their participant names;
// the run itself is the same as without statistics (its recording digest).
#include <gtest/gtest.h>
#include <pwd.h>
#include <unistd.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "child_process.h"
#include "run_support.h"
#include "test_domain.h"

namespace {

using nlohmann::json;
using shoal::test::read_file;
using shoal::test::shoal_run;
using shoal::test::source_path;

std::string host_name() {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  return host;
}

TEST(Statistics, AMonitorReadsEveryTopicAndKnowsEveryProcess) {
  const std::string log = testing::TempDir() + "/statistics-reader.log";
  shoal::ChildProcess reader("statistics reader",
                             {std::string(SHOAL_BINARY_DIR) + "/shoal-test-statistics-reader",
                              std::to_string(shoal::test::test_domain_id())},
                             log, true);
  const auto run =
      shoal_run({source_path("scenarios/paper-same-direction-6x6.yaml"), "--statistics"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto alone =
      shoal_run({source_path("scenarios/paper-same-direction-6x6.yaml"), "--in-process"});
  EXPECT_EQ(run.report["recording_digest"], alone.report["recording_digest"])
      << "statistics changed the run";

  ASSERT_FALSE(reader.poll()) << "the reader died beside the run:\n" << read_file(log);
  reader.terminate(10);
  ASSERT_EQ(reader.exit_code(), 0) << read_file(log);
  std::string out;
  char buf[4096];
  ssize_t n;
  while ((n = ::read(reader.stdout_fd(), buf, sizeof buf)) > 0)
    out.append(buf, static_cast<std::size_t>(n));
  const json got = json::parse(out, nullptr, false);
  ASSERT_FALSE(got.is_discarded()) << "the reader printed: " << out;

  for (const char* topic :
       {"_fastdds_statistics_history2history_latency", "_fastdds_statistics_network_latency",
        "_fastdds_statistics_publication_throughput", "_fastdds_statistics_subscription_throughput",
        "_fastdds_statistics_discovered_entity", "_fastdds_statistics_physical_data"})
    EXPECT_GT(got["counts"].value(topic, 0), 0) << "no sample on " << topic;

  // What crashed Fast DDS 2.9 programs beside Shoal (issue 16): no statistics
  // writer, and no writer of Shoal's, announces TypeInformation.
  EXPECT_TRUE(got["typed_topics"].empty()) << got["typed_topics"];

  // The run's processes, by participant (GUID prefix) and pid, from its report.
  std::map<std::string, std::pair<int, std::string>> expected;  // guid -> pid, name
  const json& meta = run.report["meta"];
  expected[meta["simulator"]["participant"]] = {meta["simulator"]["pid"].get<int>(), "shoal-sim"};
  std::set<unsigned> robots;
  for (const json& p : meta["processes"]) {
    if (p["role"] != "agent") continue;
    const auto ids = p["robots"].get<std::vector<unsigned>>();
    ASSERT_EQ(ids.size(), 1u) << "one robot per agent process: " << p;
    expected[p["participant"]] = {p["pid"].get<int>(),
                                  "shoal-agent robot " + std::to_string(ids.front())};
    robots.insert(ids.front());
  }
  EXPECT_EQ(robots.size(), run.report["robots"].size()) << meta;

  std::map<std::string, std::string> names;
  for (const json& p : got["participants"]) names[p["guid"]] = p["name"];
  const passwd* pw = ::getpwuid(::geteuid());
  ASSERT_NE(pw, nullptr);
  for (const auto& [guid, who] : expected) {
    const auto& [pid, name] = who;
    EXPECT_EQ(names[guid], name) << guid;
    const std::string program = name.substr(0, name.find(' '));
    // PHYSICAL_DATA is what Fast DDS itself says: host "<host>:<domain>", the pid.
    bool physical = false;
    for (const json& d : got["physical"])
      if (d["guid"] == guid) {
        physical = true;
        EXPECT_EQ(d["host"].get<std::string>().rfind(host_name(), 0), 0u) << d;
        EXPECT_EQ(d["user"], pw->pw_name) << d;
        EXPECT_EQ(d["process"], std::to_string(pid)) << d;
      }
    EXPECT_TRUE(physical) << "no PHYSICAL_DATA for " << name << " (" << guid << ")";
    // DISCOVERY_TOPIC carries the properties Shoal announces.
    bool discovered = false;
    for (const json& d : got["discovered"])
      if (d["guid"] == guid) {
        discovered = true;
        EXPECT_EQ(d["host"], host_name()) << d;
        EXPECT_EQ(d["user"], pw->pw_name) << d;
        EXPECT_EQ(d["process"], program + ":" + std::to_string(pid)) << d;
      }
    EXPECT_TRUE(discovered) << "no DISCOVERY_TOPIC sample for " << name << " (" << guid << ")";
  }
}

}  // namespace
