// The table, the JSON and the Prometheus text of one known Snapshot.
#include <gtest/gtest.h>

#include "render.h"

namespace {

using namespace shoal::monitor;

// One troop of two robots at 20 Hz for one second, seen at 0.96 s.
Snapshot known() {
  MonitorState s(7, "", 1.0);
  s.scenario("r1", "one-troop", "realtime", 20, {{1, 2}});
  s.participant("01.0f", "shoal-sim", {{"fastdds.physical_data.host", "pi\"4"}});
  s.writer("w", "01.0f", "shoal/robot_state", {"shoal/r1/troop/1"});
  s.reading("shoal/robot_state", "shoal/r1/troop/1");
  for (int k = 0; k < 20; ++k) {
    s.run_status("r1", k, 1, k * 0.05);
    for (std::uint32_t robot : {1u, 2u}) {
      s.sample("shoal/robot_state", "shoal/r1/troop/1", k * 0.05);
      s.robot_state("r1", 1, robot, k, false, false, k * 0.05);
      s.wheel_command("r1", robot, k, k * 0.05 + 0.002);
    }
  }
  s.local_info("r1", 1, 1, "maintenance", true, "none");
  return s.snapshot(0.96);
}

TEST(MonitorRender, JsonHoldsTroopsRatesLatencyAndParticipants) {
  const auto j = render_json(known());
  EXPECT_EQ(j["domain"], 7);
  ASSERT_EQ(j["runs"].size(), 1u);
  const auto& r = j["runs"][0];
  EXPECT_EQ(r["run"], "r1");
  EXPECT_EQ(r["phase"], "running");
  EXPECT_EQ(r["troops"][0]["robots"], 2);
  EXPECT_EQ(r["troops"][0]["priority"], true);
  EXPECT_EQ(r["topics"][0]["topic"], "shoal/robot_state");
  EXPECT_DOUBLE_EQ(r["topics"][0]["rate_hz"].get<double>(), 40.0);
  EXPECT_EQ(r["window"]["first_tick"], 0);
  EXPECT_EQ(r["window"]["last_tick"], 19);
  EXPECT_EQ(r["loop_latency_us"]["samples"], 40);
  EXPECT_NEAR(r["loop_latency_us"]["median"].get<double>(), 2000, 1e-3);
  EXPECT_EQ(j["participants"][0]["role"], "sim");
}

TEST(MonitorRender, PrometheusGroupsEachMetricUnderOneTypeLineAndEscapesLabels) {
  const std::string t = render_prometheus(known());
  EXPECT_NE(t.find("# TYPE shoal_topic_rate_hz gauge\n"
                   "shoal_topic_rate_hz{run=\"r1\",topic=\"shoal/robot_state\","
                   "partition=\"shoal/r1/troop/1\"} 40\n"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("shoal_troop_robots{run=\"r1\",troop=\"1\"} 2\n"), std::string::npos) << t;
  EXPECT_NE(t.find("host=\"pi\\\"4\""), std::string::npos) << t;
  EXPECT_NE(t.find("shoal_loop_latency_seconds{run=\"r1\",quantile=\"0.5\"} 0.002"),
            std::string::npos)
      << t;
  // One TYPE line per metric, however many samples it has.
  std::size_t at = 0, types = 0;
  while ((at = t.find("# TYPE shoal_troop_robots ", at)) != std::string::npos) ++types, ++at;
  EXPECT_EQ(types, 1u);
}

TEST(MonitorRender, TableShowsOneRowPerTroopAndTopic) {
  const std::string t = render_table(known(), "12:00:00");
  EXPECT_NE(t.find("run r1 (one-troop, realtime 20 Hz): running, tick 19, 20.0 ticks/s"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("troop/1"), std::string::npos) << t;
  EXPECT_NE(t.find("0/2"), std::string::npos) << t;
  EXPECT_NE(t.find("40 samples, median 2000 us"), std::string::npos) << t;
}

}  // namespace
