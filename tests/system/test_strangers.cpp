// Strangers on the domain: a lockstep paper-head-on run and a realtime
// one-troop run, at once on one domain (each the other's second run), beside
//  - a Cyclone DDS participant reading the lockstep run's troop 1,
//  - plain Fast DDS programs publishing and subscribing on topics of their
//    own, and one reading Shoal's RobotState,
//  - a pair of Fast DDS participants with DDS-Security on and a CA of their
//    own, which try to authenticate every participant they discover,
//  - and Fast DDS subscribers that come and go all along (each lives about
//    3 s): the churn under which a lockstep run once lost its Scenario, when
//    a clean-up removed shared-memory ports that live programs still wrote
//    to (docs/interop.md "Sharing a domain").
// The lockstep report is the stranger-free run's, the realtime run arrives
// with no collision, no stranger dies, each hears what it is owed, and the
// secure pair hears nothing of Shoal.
// The runs use the default profile (shared memory between processes of a
// host): there both runs lost agents at start-up, 3 times in 3, while every
// run's end still ran `fastdds shm clean`, which cut live processes of the
// other run and of the strangers off their peers (docs/interop.md "Sharing a
// domain").
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "child_process.h"
#include "command.h"
#include "run_support.h"
#include "shm_ports.h"
#include "test_domain.h"

namespace {

using nlohmann::json;
using shoal::ChildProcess;
using shoal::test::read_file;
using shoal::test::report_difference;
using shoal::test::RunResult;
using shoal::test::shm_files_of;
using shoal::test::shoal_run;
using shoal::test::source_path;

json said(ChildProcess& p) {
  std::string out;
  char buf[4096];
  ssize_t n;
  while ((n = ::read(p.stdout_fd(), buf, sizeof buf)) > 0)
    out.append(buf, static_cast<std::size_t>(n));
  return json::parse(out, nullptr, false);
}

// Subscribers of the plain Fast DDS program, one at a time, each for about
// three seconds, until `stop`: what each said, and how it ended.
struct Churned {
  int exit_code;
  json said;
};
std::vector<Churned> churn(const std::string& domain, const std::string& dir,
                           const std::atomic<bool>& stop) {
  std::vector<Churned> out;
  const std::string ff = std::string(SHOAL_BINARY_DIR) + "/shoal-test-foreign-fastdds";
  while (!stop) {
    ChildProcess p("churn", {ff, "hello-sub", domain},
                   dir + "/churn-" + std::to_string(out.size()) + ".log", true);
    for (int i = 0; i < 30 && !p.poll(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    p.terminate(10);
    out.push_back({p.exit_code(), said(p)});
  }
  return out;
}

TEST(Strangers, TwoRunsBesideEveryKindOfStrangerAreTheRunsWithoutThem) {
  const std::string bin = SHOAL_BINARY_DIR;
  const int domain_id = shoal::test::test_domain_id();
  const std::string domain = std::to_string(domain_id);
  const std::string dir = testing::TempDir() + "strangers-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const auto shm_before = shm_files_of(domain_id);
  const std::string keys = dir + "/keys";
  const auto made = shoal::test::run_shell(
      "sh " + shoal::test::shell_quote(source_path("tests/interop/make_stranger_keys.sh")) + " " +
      shoal::test::shell_quote(keys) + " 2>&1");
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const std::string lockstep_run = "strangers-lockstep-" + std::to_string(::getpid());
  const std::string realtime_run = "strangers-realtime-" + std::to_string(::getpid());

  std::map<std::string, std::unique_ptr<ChildProcess>> strangers;
  const auto start = [&](const std::string& tag, std::vector<std::string> argv) {
    strangers[tag] = std::make_unique<ChildProcess>(tag, std::move(argv), dir + "/" + tag + ".log",
                                                    tag != "cyclone");
  };
  const std::string ff = bin + "/shoal-test-foreign-fastdds";
  for (const char* role : {"hello-pub", "hello-sub", "state-sub"}) start(role, {ff, role, domain});
  start("cyclone", {bin + "/shoal-test-cyclone", "read", domain, lockstep_run, "1",
                    dir + "/cyclone.jsonl", "global", "troop/1"});
  for (const char* role : {"pub", "sub"})
    start(std::string("secure-") + role, {bin + "/shoal-test-secure-stranger", role, domain, keys});
  std::atomic<bool> stop_churn{false};
  auto churned = std::async(std::launch::async, [&] { return churn(domain, dir, stop_churn); });

  auto lockstep = std::async(std::launch::async, [&] {
    return shoal_run({source_path("scenarios/paper-head-on.yaml"), "--run", lockstep_run});
  });
  auto realtime = std::async(std::launch::async, [&] {
    return shoal_run({source_path("scenarios/one-troop.yaml"), "--mode", "realtime", "--rate", "20",
                      "--run", realtime_run});
  });
  const RunResult ls = lockstep.get(), rt = realtime.get();
  stop_churn = true;
  const std::vector<Churned> comers = churned.get();

  // Every stranger is alive, and leaves cleanly.
  std::map<std::string, json> out;
  for (auto& [tag, p] : strangers) {
    EXPECT_FALSE(p->poll()) << tag << " died beside the runs, exit " << p->exit_code() << ":\n"
                            << read_file(dir + "/" + tag + ".log");
    p->terminate(10);
    EXPECT_EQ(p->exit_code(), 0) << tag << ":\n" << read_file(dir + "/" + tag + ".log");
    if (tag != "cyclone") out[tag] = said(*p);
  }

  ASSERT_EQ(ls.exit_code, 0) << ls.output;
  const RunResult alone = shoal_run({source_path("scenarios/paper-head-on.yaml"), "--in-process"});
  ASSERT_EQ(alone.exit_code, 0) << alone.output;
  EXPECT_EQ(report_difference(ls.report, alone.report), "");
  ASSERT_EQ(rt.exit_code, 0) << rt.output;
  EXPECT_EQ(rt.report["mode"], "realtime");
  EXPECT_EQ(rt.report["summary"]["all_arrived"], true);
  EXPECT_EQ(rt.report["summary"]["collisions"], 0);
  EXPECT_NE(ls.report["meta"]["run_id"], rt.report["meta"]["run_id"]);

  // Each hears what it is owed: its partner, Shoal's troop 1 when it reads it.
  EXPECT_GT(out["hello-pub"].value("written", 0), 0) << out["hello-pub"];
  EXPECT_GT(out["hello-sub"].value("read", 0), 0) << out["hello-sub"];
  EXPECT_GT(out["state-sub"].value("read", 0), 0) << out["state-sub"];
  std::istringstream cyclone(read_file(dir + "/cyclone.jsonl"));
  std::size_t cyclone_states = 0;
  for (std::string line; std::getline(cyclone, line);)
    if (!line.empty() && json::parse(line)["topic"] == "robot_state") ++cyclone_states;
  EXPECT_GT(cyclone_states, 0u);
  // The secure pair authenticated each other and talked, refused Shoal's
  // participants (they have no identity), and heard nothing of Shoal.
  for (const char* tag : {"secure-pub", "secure-sub"}) {
    EXPECT_GE(out[tag].value("authorized", 0), 1) << tag << ": " << out[tag];
    EXPECT_GE(out[tag].value("refused", 0), 1) << tag << ": " << out[tag];
  }
  EXPECT_GT(out["secure-pub"].value("written", 0), 0) << out["secure-pub"];
  EXPECT_GT(out["secure-sub"].value("read", 0), 0) << out["secure-sub"];
  EXPECT_EQ(out["secure-sub"].value("shoal_read", -1), 0) << out["secure-sub"];

  // The comers: none crashed. (Whether each hears its publisher is between
  // strangers, over their shared memory: ForeignShmPort.* tests what Shoal's
  // clean-up owes them.)
  EXPECT_GE(comers.size(), 5u);
  for (std::size_t i = 0; i < comers.size(); ++i)
    EXPECT_EQ(comers[i].exit_code, 0)
        << "subscriber " << i << " of " << comers.size() << ": " << comers[i].said;

  // Every process is gone: the ports they left are nobody's.
  shoal::remove_closed_shm_ports(domain_id);
  EXPECT_EQ(shm_files_of(domain_id), shm_before) << "files left in /dev/shm";
  std::filesystem::remove_all(dir);
}

}  // namespace
