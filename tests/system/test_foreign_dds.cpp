// Another DDS implementation beside a run: Eclipse Cyclone DDS 0.10, with
// Shoal's types as its idlc compiles idl/shoal.idl (tests/interop,
// shoal-test-cyclone). It reads troop 1's RobotState in troop 1's partition,
// the same values the run records, and nothing of troop 2 there; GroupInfo
// only in the global partition, every troop's. A malformed RobotState it
// writes into troop 2's partition is rejected and counted by troop 2's agents
// (the processes that read that partition), reaches the report through their
// AgentReport, and changes nothing the run does.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "child_process.h"
#include "run_support.h"
#include "test_domain.h"

namespace {

using shoal::test::read_file;
using shoal::test::shm_files_of;
using shoal::test::shoal_run;
using shoal::test::source_path;

struct Pose {
  double x, y, theta;
};

// recording.csv: (tick, robot) -> pose, as the run recorded it (%.17g: exact).
std::map<std::pair<unsigned long long, unsigned>, Pose> recorded_poses(const std::string& dir) {
  std::map<std::pair<unsigned long long, unsigned>, Pose> out;
  std::istringstream in(read_file(dir + "/recording.csv"));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("tick,", 0) == 0) continue;
    std::istringstream f(line);
    std::string tick, robot, troop, x, y, theta;
    std::getline(f, tick, ',');
    std::getline(f, robot, ',');
    std::getline(f, troop, ',');
    std::getline(f, x, ',');
    std::getline(f, y, ',');
    std::getline(f, theta, ',');
    out[{std::stoull(tick), static_cast<unsigned>(std::stoul(robot))}] = {
        std::strtod(x.c_str(), nullptr), std::strtod(y.c_str(), nullptr),
        std::strtod(theta.c_str(), nullptr)};
  }
  return out;
}

std::vector<nlohmann::json> json_lines(const std::string& path) {
  std::vector<nlohmann::json> out;
  std::istringstream in(read_file(path));
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

std::string drain_stdout(shoal::ChildProcess& p) {
  std::string out;
  char buf[4096];
  ssize_t n;
  while ((n = ::read(p.stdout_fd(), buf, sizeof buf)) > 0)
    out.append(buf, static_cast<std::size_t>(n));
  return out;
}

TEST(ForeignDds, CycloneReadsTheRunsTopicsAndItsMalformedSampleIsRejected) {
  const std::string bin = std::string(SHOAL_BINARY_DIR) + "/shoal-test-cyclone";
  const int domain_id = shoal::test::test_domain_id();
  const std::string domain = std::to_string(domain_id);
  const std::string run_id = "cyclone-" + std::to_string(::getpid());
  const std::string dir = testing::TempDir();
  const std::string read_out = dir + "/cyclone-read-" + run_id + ".jsonl";
  const auto shm_before = shm_files_of(domain_id);
  // troop 1: robots 1-4; troop 2: robots 5-7, one agent process each.
  const std::set<unsigned> troop1 = {1, 2, 3, 4};
  constexpr int kTroop2Agents = 3;

  // Both start before the run, so they are matched before its first tick.
  auto reader = std::make_unique<shoal::ChildProcess>(
      "cyclone-read",
      std::vector<std::string>{bin, "read", domain, run_id, "1", read_out, "global", "troop/1"},
      dir + "/cyclone-read-" + run_id + ".log");
  auto malformed = std::make_unique<shoal::ChildProcess>(
      "cyclone-malformed",
      std::vector<std::string>{bin, "malformed", domain, run_id, "2", "5",
                               std::to_string(kTroop2Agents)},
      dir + "/cyclone-malformed-" + run_id + ".log", true);

  const auto run = shoal_run({source_path("scenarios/paper-head-on.yaml"), "--run", run_id});
  reader->terminate(10);
  ASSERT_TRUE(malformed->wait_for(60)) << "the malformed writer is still waiting";
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_EQ(reader->exit_code(), 0) << read_file(dir + "/cyclone-read-" + run_id + ".log");
  ASSERT_EQ(malformed->exit_code(), 0) << read_file(dir + "/cyclone-malformed-" + run_id + ".log");
  const auto wrote = nlohmann::json::parse(drain_stdout(*malformed));
  ASSERT_EQ(wrote["written"], 2) << wrote;
  ASSERT_EQ(wrote["acknowledged"], true) << wrote;

  // RobotState of troop 1 in troop 1's partition, pose and tick as recorded.
  const auto recorded = recorded_poses(run.dir);
  const std::string troop1_partition = "shoal/" + run_id + "/troop/1";
  std::set<unsigned long long> ticks;
  std::set<unsigned> robots;
  std::set<unsigned> group_troops;
  std::size_t states = 0;
  for (const auto& s : json_lines(read_out)) {
    if (s["topic"] == "group_info") {
      EXPECT_EQ(s["partition"], "shoal/" + run_id + "/global")
          << "GroupInfo in a troop partition: " << s;
      group_troops.insert(s["troop_id"].get<unsigned>());
      continue;
    }
    ++states;
    const auto robot = s["robot_id"].get<unsigned>();
    const auto tick = s["tick"].get<unsigned long long>();
    EXPECT_EQ(s["partition"], troop1_partition);
    ASSERT_TRUE(troop1.count(robot)) << "robot " << robot << " is not in troop 1: " << s;
    const auto it = recorded.find({tick, robot});
    ASSERT_NE(it, recorded.end()) << "not in recording.csv: " << s;
    EXPECT_EQ(s["x"].get<double>(), it->second.x) << s;
    EXPECT_EQ(s["y"].get<double>(), it->second.y) << s;
    EXPECT_EQ(s["theta"].get<double>(), it->second.theta) << s;
    ticks.insert(tick);
    robots.insert(robot);
  }
  const auto run_ticks = run.report["summary"]["ticks"].get<unsigned long long>();
  EXPECT_GE(2 * ticks.size(), run_ticks)
      << states << " states read, of " << ticks.size() << " ticks; the run had " << run_ticks;
  EXPECT_EQ(robots, troop1);
  EXPECT_EQ(group_troops, (std::set<unsigned>{1, 2}));

  // Rejected by each of troop 2's agents, once per sample, and counted in the report.
  const auto& rejected = run.report["meta"]["rejected_samples"];
  EXPECT_EQ(rejected.value("robot_state: non-finite pose", 0), kTroop2Agents) << rejected;
  EXPECT_EQ(rejected.value("robot_state: unknown robot id in robot_id", 0), kTroop2Agents)
      << rejected;
  // And not acted on: the run is the one without it.
  EXPECT_EQ(run.report["summary"]["all_arrived"], true);
  const auto alone = shoal_run({source_path("scenarios/paper-head-on.yaml"), "--in-process"});
  ASSERT_EQ(alone.exit_code, 0) << alone.output;
  EXPECT_EQ(run.report["recording_digest"], alone.report["recording_digest"]);

  std::filesystem::remove(read_out);
  EXPECT_EQ(shm_files_of(domain_id), shm_before) << "files left in /dev/shm";
}

}  // namespace
