// Bad input, refused before anything starts with exit 2: scenarios with
// file:line:col: key: what was expected, and option values naming the option.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <utility>

#include "command.h"
#include "run_support.h"

using shoal::test::run_command;
using shoal::test::shoal_cmd;
using shoal::test::write_temp_file;

namespace {

// A valid two-robot scenario, with one line replaced by the case under test.
std::string scenario_with(const std::string& from, const std::string& to) {
  std::string s =
      "name: probe\n"                                    // line 1
      "troops:\n"                                        // 2
      "  - id: 1\n"                                      // 3
      "    robots: [1, 2, 3]\n"                          // 4
      "    start: {x: 0, y: 0}\n"                        // 5
      "    target: {x: 1, y: 0}\n"                       // 6
      "    cruise_speed: 0.08\n"                         // 7
      "    formation: {shape: wedge, spacing: 0.12}\n";  // 8
  if (!from.empty()) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
  }
  return s;
}

struct Case {
  const char* name;
  std::string from, to;
  std::string expected;  // regex over the error line, after the file name
};

// gtest prints the case by its name, not its bytes.
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

class BadScenario : public ::testing::TestWithParam<Case> {};

TEST_P(BadScenario, ValidateAndRunRejectItWithALocatedMessage) {
  const Case& c = GetParam();
  const std::string file = write_temp_file("bad.yaml", scenario_with(c.from, c.to));
  const std::regex expected(
      std::regex_replace(file, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") + ":" + c.expected);
  const auto v = shoal_cmd({"validate", file});
  EXPECT_EQ(v.exit_code, 2) << v.output;
  EXPECT_TRUE(std::regex_search(v.output, expected)) << v.output;

  // `shoal run` rejects it too, before starting anything: no run folder appears.
  const std::string out = std::filesystem::path(file).parent_path().string() + "/run";
  const auto r = shoal_cmd({"run", file, "--out", out, "--domain", "1"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, expected)) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadScenario,
    ::testing::Values(
        Case{"MissingKey", "    cruise_speed: 0.08\n", "",
             R"(3:\d+: troops\[0\]\.cruise_speed: missing)"},
        Case{"WrongType", "cruise_speed: 0.08", "cruise_speed: fast",
             R"(7:19: troops\[0\]\.cruise_speed: expected a number)"},
        Case{"UnknownKey", "name: probe\n", "name: probe\ncolour: blue\n",
             R"(2:1: colour: unknown key)"},
        Case{"ZeroSpeed", "cruise_speed: 0.08", "cruise_speed: 0",
             R"(7:19: troops\[0\]\.cruise_speed: expected a number > 0)"},
        Case{"NegativeSize", "spacing: 0.12", "spacing: -0.12",
             R"(8:\d+: troops\[0\]\.formation\.spacing: expected a number in \(0, 1000\])"},
        Case{"DuplicateRobot", "robots: [1, 2, 3]", "robots: [1, 2, 2]",
             R"(4:\d+: troops\[0\]\.robots\[2\]: duplicate robot id 2)"},
        Case{"DuplicateTroop", "    formation: {shape: wedge, spacing: 0.12}\n",
             "    formation: {shape: wedge, spacing: 0.12}\n  - id: 1\n    robots: [9]\n"
             "    start: {x: 0, y: 2}\n    target: {x: 1, y: 2}\n    cruise_speed: 0.08\n",
             R"(9:\d+: troops\[1\]\.id: duplicate troop id 1)"},
        Case{"TargetEqualsStart", "target: {x: 1, y: 0}", "target: {x: 0, y: 0}",
             R"(6:\d+: troops\[0\]\.target: expected a target at least 1 mm from start)"},
        Case{"OverlappingSlots", "spacing: 0.12", "spacing: 0.05",
             R"(8:\d+: troops\[0\]\.formation\.spacing: .*overlap)"},
        // Physical ranges (docs/scenario.md "Ranges").
        Case{"TickTooShort", "name: probe\n", "name: probe\ndt: 1e-300\n",
             R"(2:5: dt: expected a number in \[0\.001, 1\] \(s\), got 1e-300)"},
        Case{"RunTooLong", "name: probe\n", "name: probe\ntime_limit: 1e300\n",
             R"(2:13: time_limit: expected a number in \(0, 86400\] \(s\))"},
        Case{"TargetOutsideTheArena", "target: {x: 1, y: 0}", "target: {x: 1e308, y: 0}",
             R"(6:17: troops\[0\]\.target\.x: expected a number in \[-1000, 1000\] \(m\))"},
        Case{"FasterThanTheRobot", "cruise_speed: 0.08", "cruise_speed: 3",
             R"(7:19: troops\[0\]\.cruise_speed: .*<= v_max = 0\.129 m/s)"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(BadInput, UnknownFlagPrintsUsageAndExitsTwo) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", "--bogus"},
        {"validate"},
        {"frobnicate"},
        {},
        // In-process: nothing to kill, no realtime clock, no pose source to delay.
        {"run", "four-way", "--in-process", "--kill", "coordinator@1"},
        {"run", "four-way", "--in-process", "--stall", "101@1:1"},
        {"run", "four-way", "--in-process", "--mode", "realtime"},
        {"run", "four-way", "--in-process", "--rate", "10"},
        {"run", "four-way", "--in-process", "--tracking-delay", "101=3"}}) {
    const auto r = shoal_cmd(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("Usage:"), std::string::npos) << r.output;
  }
}

TEST(BadInput, AKillPastTheTimeLimitIsRefused) {
  // four-way ends at 150 s at the latest: a kill at 500 s would never happen.
  const auto r = shoal_cmd({"run", "four-way", "--kill", "101@500"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--kill 101@500"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("time limit"), std::string::npos) << r.output;
}

TEST(BadInput, AMalformedOrImpossibleStallIsRefused) {
  const std::pair<const char*, const char*> cases[] = {
      {"101@3", "expected ROBOT@SECONDS:DURATION"},   {"101@3:", "expected ROBOT@SECONDS:DURATION"},
      {"101@3:0", "expected ROBOT@SECONDS:DURATION"}, {"101@-1:2", "expected ROBOT@SECONDS"},
      {"one@3:2", "expected ROBOT@SECONDS"},          {"101@3:2x", "expected ROBOT@SECONDS"},
      {"999@3:2", "not in scenario four-way"},        {"101@500:2", "time limit"}};
  for (const auto& [value, says] : cases) {
    const auto r = shoal_cmd({"run", "four-way", "--stall", value});
    EXPECT_EQ(r.exit_code, 2) << value << ": " << r.output;
    EXPECT_NE(r.output.find(std::string("--stall")), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << value << ": " << r.output;
  }
  const auto none =
      shoal_cmd({"run", "four-way", "--no-coordinator", "--stall", "coordinator@3:1"});
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find("no coordinator runs"), std::string::npos) << none.output;
}

TEST(BadInput, AMalformedOrImpossibleLoseIsRefused) {
  // four-way: robots 101..403, dt 0.05, time limit 150 s: ticks 0..2999.
  const std::pair<const char*, const char*> cases[] = {{"101", "expected ROBOT@TICK"},
                                                       {"101@", "expected ROBOT@TICK"},
                                                       {"101@2.5", "expected ROBOT@TICK"},
                                                       {"101@-1", "expected ROBOT@TICK"},
                                                       {"one@200", "expected ROBOT@TICK"},
                                                       {"101@200x", "expected ROBOT@TICK"},
                                                       {"coordinator@200", "use --kill"},
                                                       {"999@200", "not in scenario four-way"},
                                                       {"101@3000", "expected a tick below 3000"}};
  const std::string out =
      (std::filesystem::temp_directory_path() / ("shoal-bad-lose-" + std::to_string(::getpid())))
          .string();
  for (const auto& [value, says] : cases)
    for (const bool in_process : {false, true}) {
      std::vector<std::string> args = {"run",   "four-way", "--lose",   value,
                                       "--out", out,        "--domain", "1"};
      if (in_process) args.push_back("--in-process");
      const auto r = shoal_cmd(args);
      EXPECT_EQ(r.exit_code, 2) << value << ": " << r.output;
      EXPECT_NE(r.output.find(std::string("--lose ") + value + ": "), std::string::npos)
          << r.output;
      EXPECT_NE(r.output.find(says), std::string::npos) << value << ": " << r.output;
      EXPECT_FALSE(std::filesystem::exists(out)) << value;  // refused before anything starts
    }
  // Once per robot.
  const auto twice = shoal_cmd(
      {"run", "four-way", "--in-process", "--lose", "101@10", "--lose", "101@20", "--out", out});
  EXPECT_EQ(twice.exit_code, 2) << twice.output;
  EXPECT_NE(twice.output.find("101@20: robot 101 is --lose'd twice"), std::string::npos)
      << twice.output;
}

TEST(BadInput, UnreadableFileIsNamed) {
  const auto r = shoal_cmd({"validate", "/nonexistent/scenario.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent/scenario.yaml"), std::string::npos) << r.output;
}

TEST(BadInput, ProcessesRejectBadFlagsWithUsage) {
  for (const char* exe : {"shoal-sim", "shoal-agent"}) {
    const std::string cmd = std::string(SHOAL_BINARY_DIR) + "/" + exe + " --no-such-flag 2>&1";
    FILE* p = ::popen(cmd.c_str(), "r");
    std::string out;
    char buf[1024];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    const int st = ::pclose(p);
    EXPECT_EQ(WEXITSTATUS(st), 2) << exe << ": " << out;
    EXPECT_NE(out.find("Usage:"), std::string::npos) << exe << ": " << out;
  }
}

TEST(BadInput, RunFolderThatIsAFileIsRefused) {
  const std::string scenario = write_temp_file("ok.yaml", scenario_with("", ""));
  const std::string file = write_temp_file("not-a-folder", "x");
  const auto r = shoal_cmd({"run", scenario, "--in-process", "--out", file});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--out " + file), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("expected a folder path"), std::string::npos) << r.output;
}

struct BadOption {
  const char* name;
  std::vector<std::string> argv;  // argv[0]: a program in SHOAL_BINARY_DIR
  std::string says;               // the message names the option and value, and what was expected
};

void PrintTo(const BadOption& b, std::ostream* os) {
  *os << b.name;
}

class BadOptions : public ::testing::TestWithParam<BadOption> {};

TEST_P(BadOptions, AreRefusedNamingTheOptionAndExitTwo) {
  const BadOption& b = GetParam();
  std::vector<std::string> argv = b.argv;
  argv[0] = std::string(SHOAL_BINARY_DIR) + "/" + argv[0];
  const std::string out =
      (std::filesystem::temp_directory_path() / ("shoal-bad-option-" + std::to_string(::getpid())))
          .string();
  if (b.argv[0] == "shoal" && b.argv.size() > 1 && b.argv[1] == "run") {
    argv.insert(argv.end(), {"--out", out});
    if (std::find(argv.begin(), argv.end(), "--domain") == argv.end())
      argv.insert(argv.end(), {"--domain", "1"});  // never 0 or 42, should it start
  }
  const auto r = run_command(argv);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(b.says), std::string::npos) << "expected: " << b.says << "\n" << r.output;
  EXPECT_FALSE(std::filesystem::exists(out)) << "a run started";  // refused before anything starts
}

INSTANTIATE_TEST_SUITE_P(
    Table, BadOptions,
    ::testing::Values(
        // shoal run
        BadOption{"RunRateHuge",
                  {"shoal", "run", "one-troop", "--mode", "realtime", "--rate", "1e9"},
                  "--rate: expected a tick rate in (0, 1000] Hz, got 1e9"},
        BadOption{"RunRateText",
                  {"shoal", "run", "one-troop", "--rate", "fast"},
                  "--rate: expected a tick rate in (0, 1000] Hz, got fast"},
        BadOption{"RunLossTimeoutHuge",
                  {"shoal", "run", "one-troop", "--loss-timeout", "1e300"},
                  "--loss-timeout: expected a number of seconds in (0, 86400], got 1e300"},
        BadOption{"RunReadyTimeoutInf",
                  {"shoal", "run", "one-troop", "--ready-timeout", "inf"},
                  "--ready-timeout: expected a number of seconds in (0, 86400], got inf"},
        BadOption{"RunReadyTimeoutNan",
                  {"shoal", "run", "one-troop", "--ready-timeout", "nan"},
                  "--ready-timeout: expected a number of seconds in (0, 86400], got nan"},
        BadOption{"RunRobotsPerAgentZero",
                  {"shoal", "run", "one-troop", "--robots-per-agent", "0"},
                  "--robots-per-agent: expected robots per agent process, an integer in [1, 64], "
                  "got 0"},
        BadOption{"RunSeedNegative",
                  {"shoal", "run", "one-troop", "--seed", "-1"},
                  "--seed: expected a seed, an integer in [0, 18446744073709551615], got -1"},
        BadOption{"RunSeedTooLarge",
                  {"shoal", "run", "one-troop", "--seed", "18446744073709551616"},
                  "--seed: expected a seed"},
        BadOption{"RunDomainTooHigh",
                  {"shoal", "run", "--domain", "233", "one-troop"},
                  "--domain: expected a DDS domain id, an integer in [0, 232], got 233"},
        BadOption{
            "RunLogLevel",
            {"shoal", "run", "one-troop", "--log-level", "loud"},
            "--log-level: expected trace, debug, info, warn, error, critical or off, got loud"},
        BadOption{"RunKillMalformed",
                  {"shoal", "run", "one-troop", "--kill", "4"},
                  "--kill 4: expected ROBOT@SECONDS"},
        BadOption{"RunKillUnknownRobot",
                  {"shoal", "run", "one-troop", "--kill", "99@3"},
                  "--kill: robot 99 is not in scenario one-troop"},
        BadOption{"RunKillPastTheLimit",
                  {"shoal", "run", "one-troop", "--kill", "4@1e300"},
                  "--kill 4@1e300: at 1e+300 s, not before scenario one-troop's time limit"},
        BadOption{"RunStallForEver",
                  {"shoal", "run", "one-troop", "--stall", "4@3:inf"},
                  "--stall 4@3:inf: expected ROBOT@SECONDS:DURATION"},
        BadOption{"RunLoseUnknownRobot",
                  {"shoal", "run", "one-troop", "--lose", "99@10"},
                  "--lose 99@10: "},
        BadOption{"RunLosePastTheLimit",
                  {"shoal", "run", "one-troop", "--lose", "4@1000000"},
                  "--lose 4@1000000: "},
        BadOption{"RunTrackingDelayMalformed",
                  {"shoal", "run", "one-troop", "--tracking-delay", "4:2"},
                  "--tracking-delay 4:2: expected ROBOT=TICKS"},
        BadOption{"RunTrackingDelayTooLong",
                  {"shoal", "run", "one-troop", "--tracking-delay", "4=61"},
                  "--tracking-delay 4=61: expected ROBOT=TICKS, ROBOT a robot id (>= 1) and TICKS "
                  "an integer in [0, 60]"},
        BadOption{"RunTrackingDelayUnknownRobot",
                  {"shoal", "run", "one-troop", "--tracking-delay", "99=2"},
                  "--tracking-delay 99=2: robot 99 is not in scenario one-troop"},
        BadOption{"CoordinatorDiscoveryAddress",
                  {"shoal-coordinator", "--discovery-address", "localhost"},
                  "--discovery-address: expected IPv4:PORT (e.g. 10.42.7.10:11818, PORT in [1, "
                  "65535]), got localhost"},
        // shoal sweep, monitor, compose
        BadOption{"SweepJobsZero",
                  {"shoal", "sweep", "--jobs", "0"},
                  "--jobs: expected threads, an integer in [1, 1024], got 0"},
        BadOption{"SweepConfirmMoreThanCells",
                  {"shoal", "sweep", "--quick", "--confirm", "999"},
                  "--confirm 999: expected at most "},
        BadOption{"SweepSeedText",
                  {"shoal", "sweep", "--seed", "x"},
                  "--seed: expected a seed, an integer in [0, 18446744073709551615], got x"},
        BadOption{"SweepDomain",
                  {"shoal", "sweep", "--domain", "-3"},
                  "--domain: expected a DDS domain id, an integer in [0, 232], got -3"},
        BadOption{"MonitorWindowNegative",
                  {"shoal", "monitor", "--window", "-1"},
                  "--window: expected a number of seconds in [0.1, 60], got -1"},
        BadOption{"MonitorTimeoutInf",
                  {"shoal", "monitor", "--once", "--timeout", "inf"},
                  "--timeout: expected a number of seconds in (0, 86400], got inf"},
        BadOption{"MonitorPrometheusPort",
                  {"shoal", "monitor", "--prometheus", "70000"},
                  "--prometheus: expected a TCP port, an integer in [1, 65535], got 70000"},
        BadOption{"ComposeRobotsPerAgent",
                  {"shoal", "compose", "one-troop", "--out", "/tmp/x", "--robots-per-agent", "0"},
                  "--robots-per-agent: expected robots per agent service, an integer in [1, 64], "
                  "got 0"},
        BadOption{"ComposeLossTimeout",
                  {"shoal", "compose", "one-troop", "--out", "/tmp/x", "--loss-timeout", "-2"},
                  "--loss-timeout: expected a number of seconds in (0, 86400], got -2"},
        BadOption{"ComposeImageEmpty",
                  {"shoal", "compose", "one-troop", "--out", "/tmp/x", "--image", ""},
                  "--image: expected an image name, got an empty value"},
        BadOption{"ComposeDomain",
                  {"shoal", "compose", "one-troop", "--out", "/tmp/x", "--domain", "233"},
                  "--domain: expected a DDS domain id, an integer in [0, 232], got 233"},
        BadOption{"ShmCleanDomain",
                  {"shoal", "shm-clean", "--domain", "233"},
                  "--domain: expected a DDS domain id, an integer in [0, 232], got 233"},
        // the processes
        BadOption{"AgentRobotZero",
                  {"shoal-agent", "--robot", "0"},
                  "--robot: expected a robot id, an integer in [1, 4294967295], got 0"},
        BadOption{"AgentRobotsOneBad",
                  {"shoal-agent", "--robots", "1,x,3"},
                  "--robots: expected a robot id, an integer in [1, 4294967295], got x"},
        BadOption{"AgentScenarioWaitInf",
                  {"shoal-agent", "--robot", "1", "--scenario-wait", "inf"},
                  "--scenario-wait: expected a number of seconds in (0, 86400], got inf"},
        BadOption{"AgentTroopAgents",
                  {"shoal-agent", "--robot", "1", "--troop-agents", "65"},
                  "--troop-agents: expected agent processes, an integer in [0, 64], got 65"},
        BadOption{"AgentDomain",
                  {"shoal-agent", "--robot", "1", "--domain", "233"},
                  "--domain: expected a DDS domain id, an integer in [0, 232], got 233"},
        BadOption{"SimRateZero",
                  {"shoal-sim", "--scenario", "/dev/null", "--rate", "0"},
                  "--rate: expected a tick rate in (0, 1000] Hz, got 0"},
        BadOption{"SimMarkAtNegative",
                  {"shoal-sim", "--scenario", "/dev/null", "--mark-at", "-1"},
                  "--mark-at: expected seconds on the run's clock in [0, 86400], got -1"},
        BadOption{"SimTrackingDelay",
                  {"shoal-sim", "--scenario", "/dev/null", "--tracking-delay", "0=2"},
                  "--tracking-delay 0=2: expected ROBOT=TICKS"},
        BadOption{
            "SimLogLevel",
            {"shoal-sim", "--scenario", "/dev/null", "--log-level", "chatty"},
            "--log-level: expected trace, debug, info, warn, error, critical or off, got chatty"},
        BadOption{"CoordinatorIdleTimeout",
                  {"shoal-coordinator", "--idle-timeout", "0"},
                  "--idle-timeout: expected a number of seconds in (0, 86400], got 0"},
        BadOption{"CoordinatorRunAgents",
                  {"shoal-coordinator", "--run-agents", "-1"},
                  "--run-agents: expected agent processes, an integer in [0, 4096], got -1"}),
    [](const auto& p) { return std::string(p.param.name); });

}  // namespace
