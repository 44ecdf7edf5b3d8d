// A swarm across hosts (network namespaces on one LAN through a bridge): the
// simulator and the coordinator on one host, each troop's agents on a host of
// its own, started by hand as docs/hosts.md says, over UDP only. The run is
// the in-process run, outside wall_clock and meta, with simple discovery and
// with a Discovery Server; and tshark, on the bridge, reads in the simple run's
// discovery every topic, type and partition the run uses.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <utility>

#include "child_process.h"
#include "hand_run.h"
#include "host_lan.h"
#include "lan_run.h"
#include "priority_check.h"
#include "run_support.h"
#include "scenario/scenario_loader.h"
#include "shoalPubSubTypes.h"
#include "test_domain.h"
#include "topics.h"
#include "wire_capture.h"

namespace fs = std::filesystem;
using namespace shoal;
using namespace shoal::test;

namespace {

/// This domain's Fast DDS files in /dev/shm: the shared-memory ports
/// 7400 + 250 * domain .. + 249 (node/shm_ports.h), segment and mutex.
std::set<std::string> domain_shm_files(int domain) {
  std::set<std::string> out;
  const int first = 7400 + 250 * domain;
  for (const auto& e : fs::directory_iterator("/dev/shm")) {
    const std::string name = e.path().filename().string();
    for (int port = first; port < first + 250; ++port)
      if (name.find("fastrtps_port" + std::to_string(port)) != std::string::npos) out.insert(name);
  }
  return out;
}

/// What a hand-started run left: exit codes and the report.
struct HostsRun {
  std::string dir;
  std::map<std::string, int> exit_codes;  ///< per process label
  bool server_outlived_run = true;
  nlohmann::json report;  ///< with the launcher's priority figures added, as `shoal run` does
};

class SwarmAcrossHosts : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = test_domain_id();
    prefix_ = "shoal-h" + std::to_string(domain_);
    HostLan::remove_leftovers(prefix_);
    shm_before_ = domain_shm_files(domain_);
    scenario_file_ = source_path("scenarios/four-way.yaml");
    scenario_ = load_scenario_file(scenario_file_);
    ASSERT_GT(scenario_.troops.size(), 2u) << "a coordinator runs only for more than two troops";
    try {
      lan_ = std::make_unique<HostLan>(prefix_, domain_, run_hosts(scenario_));
    } catch (const std::exception& e) {
      FAIL() << "cannot make the LAN of namespaces: " << e.what();
    }
  }

  void TearDown() override {
    capture_.reset();
    processes_.clear();  // each one still running: SIGTERM, then SIGKILL
    lan_.reset();
    EXPECT_EQ(HostLan::remove_leftovers(prefix_), 0);
    EXPECT_EQ(domain_shm_files(domain_), shm_before_) << "the run left files in /dev/shm";
  }

  ChildProcess& start(const std::string& label, const std::vector<std::string>& argv,
                      const std::string& log) {
    processes_.push_back(std::make_unique<ChildProcess>(label, argv, log));
    return *processes_.back();
  }

  /// The run with every process started in its host's namespace; with
  /// `server`, a Discovery Server on the simulator's host; with `capture`,
  /// tshark on the bridge from before the first process to after the last.
  HostsRun run_across_hosts(bool server, bool capture) {
    HostsRun out;
    const std::string scenario = write_temp_file("scenario.yaml", read_file(scenario_file_));
    out.dir = fs::path(scenario).parent_path().string();
    HandRun r;
    r.scenario_file = scenario;
    r.out_dir = out.dir;
    r.run_id = std::string("hosts-") + (server ? "server-" : "simple-") + std::to_string(domain_);
    r.domain = domain_;
    r.profile = source_path("deploy/profiles/udp.xml");
    if (server)
      r.discovery_server = lan_->address_of("sim") + ":" + std::to_string(11811 + domain_);
    run_id_ = r.run_id;

    if (capture) {
      // The domain's discovery traffic: its even ports from 7400 + 250 * domain,
      // multicast (+0) and each participant's metatraffic unicast (+10 + 2 id);
      // user data (odd ports) is most of a run's packets and says no names.
      const int base = 7400 + 250 * domain_;
      const std::string filter = "udp and udp[2:2] >= " + std::to_string(base) +
                                 " and udp[2:2] < " + std::to_string(base + 250) +
                                 " and udp[2:2] & 1 = 0";
      capture_ = std::make_unique<WireCapture>(lan_->on_bridge({}), HostLan::kBridge,
                                               out.dir + "/discovery.pcapng", filter);
    }
    ChildProcess* discovery_server = nullptr;
    if (server)
      discovery_server =
          &start("fast-discovery-server", lan_->on("sim", discovery_server_command(r)),
                 out.dir + "/discovery-server.log");
    // A bound against a hang, not a figure: a lockstep run takes what it takes.
    LanRunEnd end = run_on_lan(*lan_, r, scenario_, 600.0, processes_);
    EXPECT_EQ(end.error, "");
    out.exit_codes = std::move(end.exit_codes);
    if (discovery_server) {
      out.server_outlived_run = !discovery_server->poll();
      discovery_server->terminate(2.0);
    }
    if (capture_) {
      EXPECT_EQ(capture_->stop(), 0) << "see " << capture_->file() << ".log";
    }

    if (fs::exists(out.dir + "/report.json")) {
      out.report = nlohmann::json::parse(read_file(out.dir + "/report.json"));
      // What `shoal run` adds once the simulator is done (launcher/run_command.cpp).
      add_solo_figures(out.report, scenario_, read_file(out.dir + "/recording.csv"));
    }
    return out;
  }

  static const nlohmann::json& in_process_report() {
    static const RunResult in = shoal_run({source_path("scenarios/four-way.yaml"), "--in-process"});
    EXPECT_EQ(in.exit_code, 0) << in.output;
    return in.report;
  }

  void expect_the_in_process_run(const HostsRun& run) {
    for (const auto& [label, code] : run.exit_codes)
      EXPECT_EQ(code, 0) << label << " (its log in " << run.dir << ")";
    ASSERT_FALSE(run.report.is_null()) << "no report.json in " << run.dir;
    EXPECT_TRUE(run.report["summary"]["all_arrived"].get<bool>());
    EXPECT_EQ(run.report["summary"]["collisions"].get<int>(), 0);
    // A Ready from every agent and the coordinator, each from its own host.
    EXPECT_EQ(run.report["meta"]["processes"].size(), scenario_.robot_count() + 1);
    const nlohmann::json& in = in_process_report();
    ASSERT_FALSE(in.is_null());
    EXPECT_EQ(run.report["recording_digest"], in["recording_digest"]);
    EXPECT_EQ(report_difference(in, run.report), "");
    std::printf("[ hosts ] %s: recording_digest %s, in-process %s\n", run_id_.c_str(),
                run.report["recording_digest"].dump().c_str(),
                in["recording_digest"].dump().c_str());
  }

  int domain_ = 0;
  std::string prefix_;
  std::string run_id_;
  std::string scenario_file_;
  Scenario scenario_;
  std::set<std::string> shm_before_;
  std::unique_ptr<HostLan> lan_;
  std::unique_ptr<WireCapture> capture_;
  std::vector<std::unique_ptr<ChildProcess>> processes_;
};

void expect_all(const std::set<std::string>& decoded, const std::vector<std::string>& wanted,
                const char* what) {
  for (const auto& name : wanted)
    EXPECT_TRUE(decoded.count(name)) << what << " " << name << " is not in the decoded discovery";
}

std::string listed(const std::set<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : " ") + n;
  return s;
}

}  // namespace

TEST_F(SwarmAcrossHosts, SimpleDiscoveryRunIsTheInProcessRunAndTsharkReadsItsNames) {
  const HostsRun run = run_across_hosts(false, true);
  expect_the_in_process_run(run);

  const DiscoveredNames names = decode_discovery(capture_->file());
  ASSERT_EQ(names.error, "");
  std::printf(
      "[ hosts ] tshark: %zu RTPS packets with names\n  topics: %s\n  types: %s\n"
      "  partitions: %s\n",
      names.packets, listed(names.topics).c_str(), listed(names.types).c_str(),
      listed(names.partitions).c_str());
  expect_all(names.topics,
             {topics::kRobotState, topics::kWheelCommand, topics::kLocalInfo, topics::kGroupInfo,
              topics::kArbitration, topics::kCoordinatorTick, topics::kRunStatus, topics::kScenario,
              topics::kReady},
             "topic");
  expect_all(names.types,
             {msg::RobotStatePubSubType().getName(), msg::WheelCommandPubSubType().getName(),
              msg::LocalInfoPubSubType().getName(), msg::GroupInfoPubSubType().getName(),
              msg::ArbitrationPubSubType().getName(), msg::CoordinatorTickPubSubType().getName(),
              msg::RunStatusPubSubType().getName(), msg::ScenarioTextPubSubType().getName(),
              msg::ReadyPubSubType().getName()},
             "type");
  const topics::RunPartitions partitions(run_id_);
  std::vector<std::string> wanted = {partitions.global(), partitions.actuation(),
                                     partitions.control()};
  for (const auto& t : scenario_.troops) wanted.push_back(partitions.troop(t.id));
  expect_all(names.partitions, wanted, "partition");
}

TEST_F(SwarmAcrossHosts, DiscoveryServerRunIsTheInProcessRun) {
  const HostsRun run = run_across_hosts(true, false);
  EXPECT_TRUE(run.server_outlived_run) << "see " << run.dir << "/discovery-server.log";
  expect_the_in_process_run(run);
}
