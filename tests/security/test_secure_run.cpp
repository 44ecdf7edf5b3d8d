// DDS-Security per troop, seen as a user sees it: two lockstep paper-head-on
// runs through `shoal run`, one unsecured and one with --secure, each beside
// intruders (tests/security/intruder.cpp) and under a tshark capture, over
// UDP only, and a secure realtime run beside two `shoal monitor`s. The runs
// are made once for all the checks below: each run is ~10-30 s, and seven
// separate ones would cost a minute and a half more.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>

#include "child_process.h"
#include "run_support.h"
#include "scenario/scenario_loader.h"
#include "test_domain.h"
#include "wire_capture.h"
#include "world/world.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace shoal::test {
namespace {

const std::string kCommandKey =
    "shoal/wheel_command: not from the robot's agent (its Ready's participant)";

std::string bin(const std::string& name) {
  return std::string(SHOAL_BINARY_DIR) + "/" + name;
}

std::string scratch() {
  static const std::string d = [] {
    const fs::path p = fs::temp_directory_path() / ("shoal-security-" + std::to_string(getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p.string();
  }();
  return d;
}

// What a `shoal monitor --once --json` beside a run printed, and its exit code.
struct Watched {
  int exit_code = -1;
  json document;  ///< null unless it printed one
};

// One run: its report, what each intruder and monitor saw, and its capture file.
struct Observed {
  RunResult run;
  std::map<std::string, json> intruders;
  std::map<std::string, Watched> monitors;
  std::string capture;
};

struct Intruder {
  std::string name;
  std::vector<std::string> args;  ///< beyond --domain, --run, --out, --profile
};

Observed run_beside(const std::string& scenario, const std::string& run_id,
                    const std::vector<std::string>& run_args,
                    const std::vector<Intruder>& intruders,
                    const std::vector<Intruder>& monitors = {}) {
  Observed o;
  const std::string udp = source_path("deploy/profiles/udp.xml");
  const int domain = test_domain_id();
  // RTPS ports of the domain (7400 + 250 d + ...): this run's traffic, not another test's.
  const int base = 7400 + 250 * domain;
  o.capture = scratch() + "/" + run_id + ".pcapng";
  WireCapture capture({}, "any", o.capture,
                      "udp and udp[2:2] >= " + std::to_string(base) + " and udp[2:2] < " +
                          std::to_string(base + 250));
  const auto file = [&](const std::string& name, const char* ext) {
    return scratch() + "/" + run_id + "-" + name + ext;
  };
  const std::vector<std::string> on_run = {
      "--domain", std::to_string(domain), "--run", run_id, "--profile", udp};
  const auto start = [&](std::vector<std::unique_ptr<ChildProcess>>& into, const Intruder& who,
                         std::vector<std::string> argv) {
    argv.insert(argv.end(), on_run.begin(), on_run.end());
    argv.insert(argv.end(), who.args.begin(), who.args.end());
    into.push_back(std::make_unique<ChildProcess>(who.name, argv, file(who.name, ".log")));
  };
  std::vector<std::unique_ptr<ChildProcess>> running, watching;
  for (const Intruder& i : intruders)
    start(running, i, {bin("shoal-test-intruder"), "--out", file(i.name, ".json")});
  // A monitor waits for the run to be running (up to its --timeout), watches
  // a second, prints its JSON document (docs/monitor.md) to its own file and
  // exits.
  for (const Intruder& m : monitors)
    start(watching, m,
          {"/bin/sh", "-c", "out=$1; shift; exec \"$@\" > \"$out\"", "sh", file(m.name, ".json"),
           bin("shoal"), "monitor", "--once", "--json"});
  // One agent per troop: the same report as one per robot, in a shorter run
  // (seven agents started at once: test_secure_start.cpp).
  std::vector<std::string> args = {scenario, "--agent-per-troop", "--run",
                                   run_id,   "--profile",         udp};
  args.insert(args.end(), run_args.begin(), run_args.end());
  o.run = shoal_run(args);
  for (auto& p : running) p->terminate(10.0);
  for (std::size_t i = 0; i < monitors.size(); ++i) {
    // Done long since when it saw the run; one that did not waits out its timeout.
    if (!watching[i]->wait_for(90.0)) watching[i]->terminate(5.0);
    Watched& w = o.monitors[monitors[i].name];
    w.exit_code = watching[i]->exit_code();
    const std::string text = read_file(file(monitors[i].name, ".json"));
    if (!text.empty()) w.document = json::parse(text, nullptr, false);
  }
  EXPECT_EQ(capture.stop(), 0) << "see " << o.capture << ".log";
  for (const Intruder& i : intruders) {
    const std::string out = file(i.name, ".json");
    o.intruders[i.name] = fs::exists(out) ? json::parse(read_file(out)) : json();
  }
  return o;
}

// Every robot's start pose (x, y) as the CDR of RobotState carries it: two
// little-endian doubles, side by side.
std::vector<std::string> start_poses_as_cdr() {
  const World w =
      World::from_scenario(load_scenario_file(source_path("scenarios/paper-head-on.yaml")));
  std::vector<std::string> out;
  for (const auto& s : w.states()) {
    std::string bytes(16, '\0');
    std::memcpy(bytes.data(), &s.pose.x, 8);
    std::memcpy(bytes.data() + 8, &s.pose.y, 8);
    out.push_back(bytes);
  }
  return out;
}

std::size_t occurrences(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1))
    ++n;
  return n;
}

// paper-head-on's troops and robots (so its keystore serves), 1.5 m apart on
// parallel routes of 2.4 m at 0.1 m/s: ~24 s of steady traffic in realtime,
// with no meeting to change who sends what.
std::string watched_scenario() {
  return "name: secure-watched\n"
         "dt: 0.05\n"
         "time_limit: 150\n"
         "troops:\n"
         "  - id: 1\n"
         "    robots: [1, 2, 3, 4]\n"
         "    start: {x: -1.2, y: 0.0}\n"
         "    target: {x: 1.2, y: 0.0}\n"
         "    cruise_speed: 0.1\n"
         "    formation: {shape: wedge, spacing: 0.12}\n"
         "  - id: 2\n"
         "    robots: [5, 6, 7]\n"
         "    start: {x: 1.2, y: 1.5}\n"
         "    target: {x: -1.2, y: 1.5}\n"
         "    cruise_speed: 0.1\n"
         "    formation: {shape: wedge, spacing: 0.12}\n";
}

class SecureRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    keys_ = scratch() + "/keys";
    const std::string other = scratch() + "/other-keys";  // another identity CA altogether
    ASSERT_EQ(shoal_cmd({"keys", "paper-head-on", "--out", keys_, "-q"}).exit_code, 0);
    ASSERT_EQ(shoal_cmd({"keys", "paper-head-on", "--out", other, "-q"}).exit_code, 0);
    reference_ = new RunResult(shoal_run({"paper-head-on", "--in-process"}));
    const std::string tag = std::to_string(getpid());
    // A hijacker of robot 5 on an unsecured run: nothing stops it but the binding.
    unsecured_ = new Observed(
        run_beside("paper-head-on", "plain-" + tag, {}, {{"hijacker", {"--robot", "5"}}}));
    secure_ = new Observed(run_beside(
        "paper-head-on", "secure-" + tag, {"--secure", keys_},
        {// Robot 3's own valid identity writing commands keyed robot 5.
         {"hijacker", {"--robot", "5", "--troop", "1", "--secure", keys_, "--identity", "robot-3"}},
         {"unauthenticated", {"--robot", "5", "--troop", "2"}},
         {"other-ca", {"--robot", "5", "--troop", "1", "--secure", other, "--identity", "robot-3"}},
         {"troop-1-prober",
          {"--mode", "partition", "--own-troop", "1", "--troop", "2", "--secure", keys_,
           "--identity", "robot-1"}}}));
    // The monitors watch a realtime run of their own. A lockstep run is over
    // in seconds, and on a loaded host a secure monitor's handshakes with
    // each process can take as long: it saw the run's writers gone before its
    // window, or no run at all. This run's steady traffic lasts ~24 s, so its
    // window falls inside it. The plain monitor waits as long as that traffic
    // lasts: had it been able to read the run, it would have seen it by then.
    watched_ = new Observed(
        run_beside(write_temp_file("secure-watched.yaml", watched_scenario()), "watched-" + tag,
                   {"--secure", keys_, "--mode", "realtime", "--rate", "20"}, {},
                   {{"secure-monitor", {"--secure", keys_, "--timeout", "60"}},
                    {"plain-monitor", {"--timeout", "30"}}}));
  }
  static void TearDownTestSuite() {
    delete reference_;
    delete unsecured_;
    delete secure_;
    delete watched_;
    fs::remove_all(scratch());
  }
  static std::string keys_;
  static RunResult* reference_;
  static Observed* unsecured_;
  static Observed* secure_;
  static Observed* watched_;
};
std::string SecureRun::keys_;
RunResult* SecureRun::reference_ = nullptr;
Observed* SecureRun::unsecured_ = nullptr;
Observed* SecureRun::secure_ = nullptr;
Observed* SecureRun::watched_ = nullptr;

TEST_F(SecureRun, BothRunsSucceedAndTheSecureReportEqualsTheUnsecuredOne) {
  ASSERT_EQ(reference_->exit_code, 0) << reference_->output;
  ASSERT_EQ(unsecured_->run.exit_code, 0) << unsecured_->run.output;
  ASSERT_EQ(secure_->run.exit_code, 0) << secure_->run.output;
  EXPECT_EQ(report_difference(unsecured_->run.report, secure_->run.report), "");
  EXPECT_EQ(report_difference(reference_->report, secure_->run.report), "");
}

TEST_F(SecureRun, AnotherParticipantsCommandsForARobotAreRejectedAndCountedUnsecured) {
  const json& h = unsecured_->intruders.at("hijacker");
  ASSERT_TRUE(h.value("participant", false)) << h.dump();
  EXPECT_GT(h.value("status_read", 0), 0) << h.dump();
  EXPECT_GT(h.value("command_readers_matched", 0), 0) << h.dump();
  EXPECT_GT(h.value("commands_written", 0), 0) << h.dump();
  // The run is the one it would have been without the hijacker.
  EXPECT_EQ(report_difference(reference_->report, unsecured_->run.report), "");
  EXPECT_GT(unsecured_->run.report["meta"]["rejected_samples"].value(kCommandKey, 0), 0)
      << unsecured_->run.report["meta"]["rejected_samples"].dump();
}

TEST_F(SecureRun, ARobotsOwnValidIdentityCannotCommandAnotherRobot) {
  const json& h = secure_->intruders.at("hijacker");
  ASSERT_TRUE(h.value("participant", false)) << h.dump();
  EXPECT_GT(h.value("status_read", 0), 0) << h.dump();  // authenticated and granted
  EXPECT_GT(h.value("states_read", 0), 0) << h.dump();  // its own troop's states
  EXPECT_GT(h.value("command_readers_matched", 0), 0) << h.dump();
  EXPECT_GT(h.value("commands_written", 0), 0) << h.dump();
  EXPECT_GT(secure_->run.report["meta"]["rejected_samples"].value(kCommandKey, 0), 0)
      << secure_->run.report["meta"]["rejected_samples"].dump();
}

TEST_F(SecureRun, OutsidersReceiveNothingAndInjectNothing) {
  for (const char* name : {"unauthenticated", "other-ca"}) {
    const json& i = secure_->intruders.at(name);
    ASSERT_TRUE(i.value("participant", false)) << name << ": " << i.dump();
    EXPECT_GT(i.value("commands_written", 0), 0) << name << ": " << i.dump();
    EXPECT_EQ(i.value("states_read", -1), 0) << name << ": " << i.dump();
    EXPECT_EQ(i.value("status_read", -1), 0) << name << ": " << i.dump();
    EXPECT_EQ(i.value("command_readers_matched", -1), 0) << name << ": " << i.dump();
  }
  // Not even rejected: none of their commands reached the simulator's reader.
  // The hijacker (authenticated) is the only one whose commands were.
  EXPECT_EQ(report_difference(reference_->report, secure_->run.report), "");
}

TEST_F(SecureRun, ATroopsIdentityCannotReadAnotherTroop) {
  const json& p = secure_->intruders.at("troop-1-prober");
  ASSERT_TRUE(p.value("participant", false)) << p.dump();
  EXPECT_FALSE(p.value("foreign_reader_created", true)) << p.dump();
  EXPECT_GT(p.value("own_states_before_move", 0), 0) << p.dump();
  EXPECT_EQ(p.value("foreign_states_after_move", -1), 0) << p.dump();
}

TEST_F(SecureRun, TheWireCarriesNoPayloadWhenSecure) {
  const std::string plain = read_file(unsecured_->capture), secure = read_file(secure_->capture);
  std::size_t in_plain = 0, in_secure = 0;
  for (const std::string& pose : start_poses_as_cdr()) {
    in_plain += occurrences(plain, pose);
    in_secure += occurrences(secure, pose);
  }
  EXPECT_GT(in_plain, 0u) << "the unsecured capture " << unsecured_->capture
                          << " should hold the start poses";
  EXPECT_EQ(in_secure, 0u) << secure_->capture;
  EXPECT_GT(occurrences(plain, "cruise_speed"), 0u);  // the scenario text, as published
  EXPECT_EQ(occurrences(secure, "cruise_speed"), 0u);
  // The secure capture is not empty: it holds the run, encrypted.
  EXPECT_GT(occurrences(secure, "RTPS"), 1000u);
}

// The monitor's read-only identity reads the secure run as an unsecured
// monitor reads an unsecured one: its troops, and its topics at their rates.
// A monitor without an identity sees no run at all.
TEST_F(SecureRun, TheMonitorsIdentityReadsTheSecureRunAndNoOtherMonitorDoes) {
  ASSERT_EQ(watched_->run.exit_code, 0) << watched_->run.output;
  const Watched& m = watched_->monitors.at("secure-monitor");
  ASSERT_EQ(m.exit_code, 0) << m.document.dump();
  ASSERT_TRUE(m.document.is_object()) << "no JSON document from shoal monitor --secure";
  ASSERT_EQ(m.document["runs"].size(), 1u) << m.document.dump();
  const json& run = m.document["runs"][0];
  EXPECT_EQ(run["troops"].size(), 2u) << run.dump();
  bool states = false;
  for (const json& t : run["topics"])
    if (t["topic"] == "shoal/robot_state" && t.value("rate_hz", 0.0) > 0) states = true;
  EXPECT_TRUE(states) << run["topics"].dump();
  const Watched& plain = watched_->monitors.at("plain-monitor");
  EXPECT_NE(plain.exit_code, 0) << plain.document.dump();
  EXPECT_FALSE(plain.document.is_object() && !plain.document["runs"].empty())
      << plain.document.dump();
}

}  // namespace
}  // namespace shoal::test
