// `shoal monitor` attached to real runs over DDS: what it reports against the
// run's own report, and that a run with it attached is the run without it.
#include <gtest/gtest.h>
#include <httplib.h>
#include <sys/wait.h>

#include <csignal>
#include <thread>

#include <array>
#include <cstdio>
#include <future>
#include <map>
#include <string>
#include <vector>

#include "child_process.h"
#include "run_support.h"
#include "test_domain.h"

namespace {

using nlohmann::json;
using shoal::test::RunResult;
using shoal::test::shoal_run;

// Two troops, far apart, each driving 2 x `half` m at 0.1 m/s: no meeting to
// change who sends what. half 0.6: about 12 s of steady traffic in realtime.
std::string two_troops(const std::string& half) {
  return "name: monitor-two-troops\n"
         "dt: 0.05\n"
         "time_limit: 150\n"
         "troops:\n"
         "  - id: 1\n"
         "    robots: [1, 2, 3]\n"
         "    start: {x: -" +
         half +
         ", y: 0.0}\n"
         "    target: {x: " +
         half +
         ", y: 0.0}\n"
         "    cruise_speed: 0.1\n"
         "    formation: {shape: wedge, spacing: 0.12}\n"
         "  - id: 2\n"
         "    robots: [11, 12]\n"
         "    start: {x: " +
         half +
         ", y: 1.5}\n"
         "    target: {x: -" +
         half +
         ", y: 1.5}\n"
         "    cruise_speed: 0.1\n"
         "    formation: {shape: line, spacing: 0.12}\n";
}

struct Monitor {
  int exit_code = -1;
  std::string out;
  json doc;
};

// `shoal monitor ARGS --domain <the test's>`: its stdout (the document) apart
// from its stderr (messages), which goes to the test's log.
Monitor monitor(const std::vector<std::string>& args) {
  std::string cmd = std::string(SHOAL_BINARY_DIR) + "/shoal monitor";
  for (const auto& a : args) cmd += " '" + a + "'";
  cmd += " --domain " + std::to_string(shoal::test::test_domain_id());
  Monitor m;
  FILE* p = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  std::size_t n;
  while (p && (n = std::fread(buf.data(), 1, buf.size(), p)) > 0) m.out.append(buf.data(), n);
  const int st = p ? ::pclose(p) : -1;
  m.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  m.doc = json::parse(m.out, nullptr, false);
  return m;
}

const json* find_topic(const json& run, const std::string& topic, const std::string& partition) {
  for (const auto& t : run["topics"])
    if (t["topic"] == topic && t["partition"] == partition) return &t;
  return nullptr;
}

TEST(Monitor, OnceJsonOfARealtimeRunMatchesItsReport) {
  const std::string scenario = shoal::test::write_temp_file("monitor.yaml", two_troops("0.6"));
  const std::string run_id = "monitor-rt";
  auto run = std::async(std::launch::async, [&] {
    return shoal_run({scenario, "--mode", "realtime", "--rate", "20", "--run", run_id});
  });
  const Monitor m =
      monitor({"--once", "--json", "--run", run_id, "--window", "2", "--timeout", "120"});
  const RunResult r = run.get();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(m.exit_code, 0) << m.out;
  ASSERT_FALSE(m.doc.is_discarded()) << m.out;
  ASSERT_EQ(m.doc["runs"].size(), 1u) << m.out;
  const json& seen = m.doc["runs"][0];
  EXPECT_EQ(seen["run"], run_id);
  EXPECT_EQ(seen["phase"], "running");

  // The window lies inside the run's steady part: after tick 0, and ended a
  // second before the run did.
  const auto ticks = r.report["summary"]["ticks"].get<std::uint64_t>();
  ASSERT_FALSE(seen["window"]["first_tick"].is_null()) << m.out;
  EXPECT_GT(seen["window"]["first_tick"].get<std::uint64_t>(), 0u);
  EXPECT_LT(seen["window"]["last_tick"].get<std::uint64_t>() + 20, ticks) << m.out;

  // Troops and their robots, as the report has them.
  std::map<std::uint32_t, std::size_t> robots;
  for (const auto& t : r.report["troops"])
    robots[t["id"].get<std::uint32_t>()] = t["robots"].size();
  std::map<std::uint32_t, std::size_t> monitored;
  for (const auto& t : seen["troops"])
    monitored[t["id"].get<std::uint32_t>()] = t["robots"].get<std::size_t>();
  EXPECT_EQ(monitored, robots) << m.out;

  // Counts: one sample per instance on each topic and partition for every
  // tick of the window (the RunStatus samples the monitor took in it), within
  // 10 %, and the rate is the window's count over its 2 s. Whether those rates
  // match the run's achieved tick rate is a timing claim, which holds only
  // while the loop keeps its pace through the window: `make bench` measures
  // it on a quiet machine; it is not asserted here.
  const double window_ticks = seen["window"]["ticks"].get<double>();
  ASSERT_GT(window_ticks, 0) << m.out;
  const std::string prefix = "shoal/" + run_id + "/";
  std::size_t all = 0;
  const auto expect_rate = [&](const std::string& topic, const std::string& partition,
                               std::size_t instances) {
    const json* t = find_topic(seen, topic, prefix + partition);
    ASSERT_NE(t, nullptr) << topic << " in " << partition << " not reported:\n" << m.out;
    const double samples = (*t)["samples"].get<double>();
    EXPECT_NEAR(samples, window_ticks * instances, 0.1 * window_ticks * instances)
        << topic << " in " << partition << ": " << t->dump();
    EXPECT_DOUBLE_EQ((*t)["rate_hz"].get<double>(), samples / 2.0) << t->dump();
  };
  for (const auto& [troop, n] : robots) {
    expect_rate("shoal/robot_state", "troop/" + std::to_string(troop), n);
    all += n;
  }
  expect_rate("shoal/wheel_command", "actuation", all);
  expect_rate("shoal/run_status", "run", 1);
  expect_rate("shoal/group_info", "global", robots.size());

  // Every command answered a state the monitor saw.
  EXPECT_GT(seen["loop_latency_us"]["samples"].get<std::size_t>(), 0u) << m.out;
  // The simulator and one agent per robot, by their participant names.
  std::size_t agents = 0, sims = 0;
  for (const auto& p : m.doc["participants"]) {
    agents += p["role"] == "agent";
    sims += p["role"] == "sim";
  }
  EXPECT_EQ(sims, 1u) << m.out;
  EXPECT_EQ(agents, all) << m.out;
}

TEST(Monitor, ALockstepRunWithAMonitorAttachedIsTheRunWithout) {
  // Lockstep runs as fast as the processes go (some 600 ticks/s on 2 cores):
  // 12 m, some 2 400 ticks, so that the monitor's readers match well before
  // the run ends.
  const std::string scenario = shoal::test::write_temp_file("monitor.yaml", two_troops("6.0"));
  const RunResult alone = shoal_run({scenario});
  ASSERT_EQ(alone.exit_code, 0) << alone.output;
  // The monitor is there before the run starts (its participant discovered
  // while every process waits for its peers) and reads it mid-run.
  auto watched = std::async(std::launch::async, [&] {
    return monitor(
        {"--once", "--json", "--run", "monitor-ls", "--window", "2", "--timeout", "120"});
  });
  const RunResult with = shoal_run({scenario, "--run", "monitor-ls"});
  const Monitor m = watched.get();
  ASSERT_EQ(with.exit_code, 0) << with.output;
  ASSERT_EQ(m.exit_code, 0) << m.out;
  ASSERT_FALSE(m.doc.is_discarded()) << m.out;
  ASSERT_EQ(m.doc["runs"].size(), 1u) << m.out;
  // It read the run: states of both troops reached it.
  std::size_t troops_read = 0;
  for (const auto& t : m.doc["runs"][0]["topics"])
    troops_read += t["topic"] == "shoal/robot_state" && t["total"].get<std::size_t>() > 0;
  EXPECT_EQ(troops_read, 2u) << m.out;
  EXPECT_EQ(with.report["recording_digest"], alone.report["recording_digest"]);
  EXPECT_EQ(shoal::test::report_difference(alone.report, with.report), "");
}

// The value of the sample `series` (name and labels) in a Prometheus text
// exposition; -1 when it has none.
double value_of(const std::string& text, const std::string& series) {
  const auto at = text.find(series + " ");
  if (at == std::string::npos) return -1;
  try {
    return std::stod(text.substr(at + series.size() + 1));
  } catch (const std::logic_error&) {
    return -1;
  }
}

TEST(Monitor, PrometheusServesTheRunsTroopsAndRatesWhileItRuns) {
  const std::string scenario = shoal::test::write_temp_file("monitor.yaml", two_troops("0.6"));
  const std::string run_id = "monitor-prom";
  const int domain = shoal::test::test_domain_id();
  const int port = 20000 + domain;  // the test's domain is its own, so is this port
  shoal::ChildProcess mon(
      "shoal monitor",
      {std::string(SHOAL_BINARY_DIR) + "/shoal", "monitor", "--prometheus", std::to_string(port),
       "--run", run_id, "--domain", std::to_string(domain)},
      testing::TempDir() + "/monitor-prometheus.log");
  auto run = std::async(std::launch::async, [&] {
    return shoal_run({scenario, "--mode", "realtime", "--rate", "20", "--run", run_id});
  });

  // Scraped as Prometheus would, until the run's last troop has a rate.
  httplib::Client http("127.0.0.1", port);
  const std::string wanted = "shoal_topic_rate_hz{run=\"" + run_id +
                             "\",topic=\"shoal/robot_state\",partition=\"shoal/" + run_id +
                             "/troop/2\"}";
  int status = 0;
  std::string type, body;
  while (run.wait_for(std::chrono::milliseconds(500)) != std::future_status::ready) {
    const auto res = http.Get("/metrics");
    if (!res) continue;
    status = res->status;
    type = res->get_header_value("Content-Type");
    body = res->body;
    if (value_of(body, wanted) > 0) break;
  }
  const RunResult r = run.get();
  mon.signal(SIGTERM);
  ASSERT_TRUE(mon.wait_for(10)) << "shoal monitor did not end on SIGTERM";
  EXPECT_EQ(mon.exit_code(), 0);
  ASSERT_EQ(r.exit_code, 0) << r.output;

  EXPECT_EQ(status, 200);
  EXPECT_EQ(type.rfind("text/plain; version=0.0.4", 0), 0u) << type;
  EXPECT_NE(body.find("# TYPE shoal_topic_rate_hz gauge"), std::string::npos) << body;
  EXPECT_GT(value_of(body, wanted), 0) << wanted << " has no rate in\n" << body;
  for (const auto& t : r.report["troops"]) {
    const std::string line = "shoal_troop_robots{run=\"" + run_id + "\",troop=\"" +
                             std::to_string(t["id"].get<int>()) + "\"} " +
                             std::to_string(t["robots"].size()) + "\n";
    EXPECT_NE(body.find(line), std::string::npos) << line << " not in\n" << body;
  }
}

TEST(Monitor, OnceOnADomainWithNothingOfShoalSaysSoAndFails) {
  const Monitor m = monitor({"--once", "--json", "--timeout", "2"});
  EXPECT_EQ(m.exit_code, 1);
  EXPECT_TRUE(m.out.empty()) << m.out;  // no document on stdout
}

}  // namespace
