// Shoal across hosts on a lossy LAN: every host drops 20 % of the UDP
// datagrams it receives (tests/hosts/udp_loss.cpp), on the lossy-network
// profile (deploy/profiles/udp-lossy.xml). Lockstep waits for every sample,
// and reliable QoS resends every lost one, so the run is the loss-free run
// (the in-process run, which the loss-free runs across hosts equal:
// test_hosts.cpp) outside wall_clock and meta, to the recording's digest.
// Lockstep under that loss makes 1 to 3 ticks a second on a loaded machine,
// so it runs the first 10 s of paper-head-on (200 ticks). Realtime does
// not wait: a command that comes late is held, and wall_clock counts those
// ticks; the robots still never touch. Realtime runs the first 30 s: the
// troops are closest at 19.8 s and within 0.5 m of each other from 12.4 s
// to 24 s (the in-process recording), so that is the meeting whole.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "host_lan.h"
#include "lossy_run.h"
#include "run_support.h"
#include "test_domain.h"

namespace fs = std::filesystem;
using namespace shoal::test;

namespace {

class LossyLanRun : public ::testing::Test {
 protected:
  void SetUp() override {
    prefix_ = "shoal-n" + std::to_string(test_domain_id());
    HostLan::remove_leftovers(prefix_);
    shm_before_ = shm_files();
  }
  void TearDown() override {
    EXPECT_EQ(HostLan::remove_leftovers(prefix_), 0) << "the run left namespaces behind";
    EXPECT_EQ(shm_files(), shm_before_) << "the run left files in /dev/shm";
  }

  /// This domain's Fast DDS files in /dev/shm (ports 7400 + 250 * domain on):
  /// other runs on the machine make and remove their own meanwhile.
  static std::set<std::string> shm_files() {
    std::set<std::string> out;
    const int first = 7400 + 250 * test_domain_id();
    for (const auto& e : fs::directory_iterator("/dev/shm")) {
      const std::string name = e.path().filename().string();
      for (int port = first; port < first + 250; ++port)
        if (name.find("fastrtps_port" + std::to_string(port)) != std::string::npos)
          out.insert(name);
    }
    return out;
  }

  LossyRunResult run(const std::string& mode, int percent, double time_limit_s = 0) {
    LossyRunOptions o;
    o.time_limit_s = time_limit_s;
    o.scenario_file = source_path("scenarios/paper-head-on.yaml");
    o.out_dir = fs::path(write_temp_file("scenario.yaml", "")).parent_path().string();
    o.domain = test_domain_id();
    o.mode = mode;
    o.udp_loss_percent = percent;
    LossyRunResult r = run_on_lossy_lan(o);
    std::printf("[ lossy ] %s at %d %%: %ld datagrams dropped, folder %s\n", mode.c_str(), percent,
                r.udp_dropped, r.dir.c_str());
    return r;
  }

  std::string prefix_;
  std::set<std::string> shm_before_;
};

}  // namespace

TEST_F(LossyLanRun, LockstepUnder20PercentLossIsTheLossFreeRun) {
  constexpr double kSeconds = 10;
  const std::string first_seconds =
      fs::path(write_temp_file("scenario.yaml", "")).parent_path().string() + "/short.yaml";
  write_time_limited(source_path("scenarios/paper-head-on.yaml"), kSeconds, first_seconds);
  const RunResult in = shoal_run({first_seconds, "--in-process"});
  ASSERT_FALSE(in.report.is_null()) << in.output;
  ASSERT_LE(in.report["summary"]["ticks"].get<int>(), 201) << "10 s of dt 0.05";
  const LossyRunResult r = run("lockstep", 20, kSeconds);
  ASSERT_EQ(r.error, "");
  for (const auto& [label, code] : r.exit_codes) EXPECT_EQ(code, 0) << label << ", see " << r.dir;
  EXPECT_GT(r.udp_dropped, 0) << "the LAN lost nothing: the test tested no loss";
  ASSERT_FALSE(r.report.is_null());
  EXPECT_EQ(r.report["summary"]["lost"].size(), 0u) << r.report["summary"]["lost"].dump();
  EXPECT_EQ(r.report["recording_digest"], in.report["recording_digest"]);
  EXPECT_EQ(report_difference(in.report, r.report), "");
}

TEST_F(LossyLanRun, RealtimeUnder20PercentLossHasNoCollisionAndCountsHeldCommands) {
  const LossyRunResult r = run("realtime", 20, 30);
  ASSERT_EQ(r.error, "");
  EXPECT_GT(r.udp_dropped, 0) << "the LAN lost nothing: the test tested no loss";
  ASSERT_FALSE(r.report.is_null());
  EXPECT_EQ(r.report["summary"]["collisions"].get<int>(), 0) << "see " << r.dir;
  // A lost command is resent, but after its tick was stepped: the robot drove
  // on the one before, and the report counts it.
  const nlohmann::json& held = r.report["wall_clock"]["held_commands"];
  ASSERT_TRUE(held.is_number_integer()) << r.report["wall_clock"].dump();
  EXPECT_GT(held.get<long>(), 0);
  std::printf("[ lossy ] realtime: held_commands %ld, all_arrived %s, lost %s\n", held.get<long>(),
              r.report["summary"]["all_arrived"].dump().c_str(),
              r.report["summary"]["lost"].dump().c_str());
}
