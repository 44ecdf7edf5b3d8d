// The scenario loader's physical and wire ranges (core/scenario/scenario_bounds.h):
// each out-of-range value is refused where it stands, saying what was expected.
#include <gtest/gtest.h>

#include <string>

#include "scenario/scenario_bounds.h"
#include "scenario/scenario_loader.h"
#include "scenario_errors.h"

namespace shoal {
namespace {

// A valid scenario; each case breaks one value. Line numbers: 1 name, 2 dt,
// 3 time_limit, 4 robot, 5 method, 6 troops, 7 id, 8 robots, 9 start,
// 10 target, 11 cruise_speed, 12 formation.
const std::string kBase = R"(name: t
dt: 0.05
time_limit: 120
robot: {body_radius: 0.037, wheel_speed_max: 0.129}
method: {arrive_radius: 0.03}
troops:
  - id: 1
    robots: [1, 2, 3]
    start: {x: 0, y: 0}
    target: {x: 1, y: 0}
    cruise_speed: 0.08
    formation: {shape: wedge, spacing: 0.12}
)";

std::string with(const std::string& from, const std::string& to) {
  return test::replaced_once(kBase, from, to);
}

struct Range {
  const char* name;
  std::string from, to;
  int line, column;
  std::string key;
  std::string message;  // what the error must say (part of it)
};

void PrintTo(const Range& r, std::ostream* os) {
  *os << r.name;
}

class OutOfRange : public ::testing::TestWithParam<Range> {};

TEST_P(OutOfRange, IsRefusedWhereItStandsSayingWhatWasExpected) {
  const Range& r = GetParam();
  const ScenarioError e = test::only_error(with(r.from, r.to));
  EXPECT_EQ(e.line, r.line) << e.format();
  EXPECT_EQ(e.column, r.column) << e.format();
  EXPECT_EQ(e.key, r.key) << e.format();
  EXPECT_CONTAINS(e.message, r.message);
}

INSTANTIATE_TEST_SUITE_P(
    Scenario, OutOfRange,
    ::testing::Values(
        Range{"DtTiny", "dt: 0.05", "dt: 1e-300", 2, 5, "dt",
              "expected a number in [0.001, 1] (s), got 1e-300"},
        Range{"DtLong", "dt: 0.05", "dt: 2", 2, 5, "dt", "expected a number in [0.001, 1] (s)"},
        Range{"TimeLimitHuge", "time_limit: 120", "time_limit: 1e300", 3, 13, "time_limit",
              "expected a number in (0, 86400] (s), one day at most, got 1e300"},
        Range{"TimeLimitZero", "time_limit: 120", "time_limit: 0", 3, 13, "time_limit",
              "expected a number in (0, 86400] (s)"},
        Range{"TimeLimitBelowOneTick", "time_limit: 120", "time_limit: 0.01", 3, 13, "time_limit",
              "expected time_limit >= dt = 0.05 s (at least one tick), got 0.01"},
        Range{"TargetFarAway", "target: {x: 1, y: 0}", "target: {x: 1e308, y: 0}", 10, 17,
              "troops[0].target.x", "expected a number in [-1000, 1000] (m), got 1e308"},
        Range{"StartFarAway", "start: {x: 0, y: 0}", "start: {x: 0, y: -1000.5}", 9, 22,
              "troops[0].start.y", "expected a number in [-1000, 1000] (m)"},
        Range{"SpacingTooLarge", "spacing: 0.12", "spacing: 5000", 12, 40,
              "troops[0].formation.spacing", "expected a number in (0, 1000] (m), got 5000"},
        Range{"RadiusTooLarge", "body_radius: 0.037", "body_radius: 2000", 4, 22,
              "robot.body_radius", "expected a number in (0, 1000] (m)"},
        Range{"ArriveRadiusTooLarge", "arrive_radius: 0.03", "arrive_radius: 1e9", 5, 25,
              "method.arrive_radius", "expected a number in (0, 1000] (m)"},
        Range{"WheelsTooFast", "wheel_speed_max: 0.129", "wheel_speed_max: 129", 4, 46,
              "robot.wheel_speed_max", "expected a number in (0, 10] (m/s), got 129"},
        Range{"VmaxAboveTheWheels", "wheel_speed_max: 0.129}",
              "wheel_speed_max: 0.129, v_max: 0.2}", 4, 60, "robot.v_max",
              "expected a number > 0 and <= wheel_speed_max = 0.129 m/s (V_m on a straight "
              "path), got 0.2"},
        Range{"CruiseAboveVm", "cruise_speed: 0.08", "cruise_speed: 0.5", 11, 19,
              "troops[0].cruise_speed", "<= v_max = 0.129 m/s, got 0.5"},
        Range{"ArriveSpeedAboveVm", "arrive_radius: 0.03}", "arrive_radius: 0.03, arrive_speed: 1}",
              5, 45, "method.arrive_speed", "<= v_max = 0.129 m/s, got 1"},
        Range{"RobotIdZero", "robots: [1, 2, 3]", "robots: [0, 2, 3]", 8, 14, "troops[0].robots[0]",
              "expected an integer in [1, 4294967295], got 0"},
        Range{"TroopIdZero", "id: 1", "id: 0", 7, 9, "troops[0].id",
              "expected an integer in [1, 4294967295], got 0"},
        Range{"NameTooLong", "name: t", "name: " + std::string(300, 'n'), 1, 7, "name",
              "expected a non-empty string of at most 256 characters, got 300"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(ScenarioRanges, ATroopBeyondTheWireBoundIsRefused) {
  std::string robots;
  for (int i = 1; i <= 65; ++i) robots += (i > 1 ? ", " : "") + std::to_string(i);
  const ScenarioError e = test::only_error(with("robots: [1, 2, 3]", "robots: [" + robots + "]") +
                                           "");  // the wedge's geometry is not checked past it
  EXPECT_EQ(e.line, 8) << e.format();
  EXPECT_EQ(e.key, "troops[0].robots");
  EXPECT_CONTAINS(e.message, "expected at most 64 robots in a troop (the wire's bound), got 65");
}

TEST(ScenarioRanges, AScenarioTooLargeToStartSaysSo) {
  // The generator's whole budget (4096 robots) next to one troop written out:
  // one robot more than the simulator's WheelCommand reader keeps.
  const std::string yaml = kBase + R"(generate:
  - lanes: {count: 64, size: 64, spacing: 10, length: 1.5, cruise_speed: 0.08,
            origin: {x: 0, y: 5}, formation: {shape: wedge, spacing: 0.12}}
)";
  const ScenarioError e = test::only_error(yaml);
  EXPECT_EQ(e.line, 7) << e.format();  // the troops list
  EXPECT_EQ(e.key, "troops");
  EXPECT_CONTAINS(e.message, "expected at most 4096 robots in all, got 4099");
  EXPECT_CONTAINS(e.message, "cannot start");
}

TEST(ScenarioRanges, AFileTooLargeToPublishIsRefused) {
  const std::string yaml = kBase + "# " + std::string(kMaxScenarioBytes, 'x') + "\n";
  const ScenarioError e = test::only_error(yaml);
  EXPECT_EQ(e.line, 1);  // the whole file, from its start
  EXPECT_CONTAINS(e.message, "bytes; expected at most 60000");
}

TEST(ScenarioRanges, TheBoundsThemselvesAreAccepted) {
  EXPECT_NO_THROW(parse_scenario(with("dt: 0.05", "dt: 0.001"), "t.yaml"));
  EXPECT_NO_THROW(parse_scenario(with("dt: 0.05", "dt: 1"), "t.yaml"));
  EXPECT_NO_THROW(parse_scenario(with("time_limit: 120", "time_limit: 86400"), "t.yaml"));
  EXPECT_NO_THROW(
      parse_scenario(with("target: {x: 1, y: 0}", "target: {x: 1000, y: -1000}"), "t.yaml"));
  EXPECT_NO_THROW(parse_scenario(with("cruise_speed: 0.08", "cruise_speed: 0.129"), "t.yaml"));
}

}  // namespace
}  // namespace shoal
