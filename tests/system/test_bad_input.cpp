// Bad input: rejected before anything starts, with file:line:col: key: what was expected, exit 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <utility>

#include "run_support.h"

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
             R"(8:\d+: troops\[0\]\.formation\.spacing: expected a number > 0)"},
        Case{"DuplicateRobot", "robots: [1, 2, 3]", "robots: [1, 2, 2]",
             R"(4:\d+: troops\[0\]\.robots\[2\]: duplicate robot id 2)"},
        Case{"DuplicateTroop", "    formation: {shape: wedge, spacing: 0.12}\n",
             "    formation: {shape: wedge, spacing: 0.12}\n  - id: 1\n    robots: [9]\n"
             "    start: {x: 0, y: 2}\n    target: {x: 1, y: 2}\n    cruise_speed: 0.08\n",
             R"(9:\d+: troops\[1\]\.id: duplicate troop id 1)"},
        Case{"TargetEqualsStart", "target: {x: 1, y: 0}", "target: {x: 0, y: 0}",
             R"(6:\d+: troops\[0\]\.target: expected a target at least 1 mm from start)"},
        Case{"OverlappingSlots", "spacing: 0.12", "spacing: 0.05",
             R"(8:\d+: troops\[0\]\.formation\.spacing: .*overlap)"}),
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

}  // namespace
