// Scenario model (start/goal poses) and the YAML loader's validation.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "formation/formation.h"
#include "geometry/angle.h"
#include "scenario/scenario.h"
#include "scenario/scenario_loader.h"
#include "scenario_errors.h"

namespace shoal {
namespace {

constexpr double kTol = 1e-9;

// A valid scenario; tests break one thing in it at a time. Line numbers:
// 1 name, 2 troops, 3 id, 4 robots, 5 start, 6 target, 7 cruise_speed, 8 formation.
const std::string kBase = R"(name: t
troops:
  - id: 1
    robots: [1, 2, 3]
    start: {x: 0, y: 0}
    target: {x: 1, y: 0}
    cruise_speed: 0.08
    formation: {shape: wedge, spacing: 0.12}
)";

/// kBase with the first occurrence of `from` replaced by `to`.
std::string with(const std::string& from, const std::string& to, std::string base = kBase) {
  return test::replaced_once(std::move(base), from, to);
}

using test::contains;
using test::errors_of;
using test::joined;
using test::only_error;

// ------------------------------------------------------------------ model ---

TEST(ScenarioModel, ShippedOneTroopLoads) {
  const Scenario s =
      load_scenario_file(std::string(SHOAL_SOURCE_DIR) + "/scenarios/one-troop.yaml");
  EXPECT_EQ(s.name, "one-troop");
  EXPECT_DOUBLE_EQ(s.dt, 0.05);
  EXPECT_DOUBLE_EQ(s.time_limit, 120.0);
  EXPECT_EQ(s.domain, kDefaultDomain);  // the file names none
  ASSERT_EQ(s.troops.size(), 1u);
  EXPECT_EQ(s.robot_count(), 7u);
  EXPECT_EQ(s.all_robots(), (std::vector<RobotId>{1, 2, 3, 4, 5, 6, 7}));

  const TroopSpec& t = s.troops[0];
  EXPECT_EQ(t.id, 1u);
  EXPECT_DOUBLE_EQ(t.cruise_speed, 0.08);
  EXPECT_EQ(t.formation.shape, "wedge");
  ASSERT_EQ(t.formation.slots.size(), 6u);
  EXPECT_DOUBLE_EQ(route_heading(t), 0.0);

  // Leader at the start, followers behind it, alternating left and right.
  const Pose2 leader = start_pose(s, t, 0);
  EXPECT_NEAR(leader.x, 0.0, kTol);
  EXPECT_NEAR(leader.y, 0.0, kTol);
  EXPECT_NEAR(leader.theta, 0.0, kTol);
  const Pose2 first = start_pose(s, t, 1);
  EXPECT_NEAR(first.x, -0.12, kTol);
  EXPECT_NEAR(first.y, 0.12, kTol);
  EXPECT_NEAR(first.theta, 0.0, kTol);
  const Pose2 second = start_pose(s, t, 2);
  EXPECT_NEAR(second.x, -0.12, kTol);
  EXPECT_NEAR(second.y, -0.12, kTol);
  for (std::size_t i = 1; i < t.robots.size(); ++i) EXPECT_LT(start_pose(s, t, i).x, -0.1) << i;

  // Goals: the same formation, translated to the target, heading along the route.
  const Pose2 goal = goal_pose(s, t, 0);
  EXPECT_NEAR(goal.x, 2.0, kTol);
  EXPECT_NEAR(goal.y, 0.0, kTol);
  for (std::size_t i = 0; i < t.robots.size(); ++i) {
    const Pose2 a = start_pose(s, t, i), b = goal_pose(s, t, i);
    EXPECT_NEAR(b.x - a.x, 2.0, kTol) << i;
    EXPECT_NEAR(b.y - a.y, 0.0, kTol) << i;
    EXPECT_NEAR(b.theta, 0.0, kTol) << i;
  }
}

TEST(ScenarioModel, LookupsByRobotAndTroop) {
  const Scenario s = parse_scenario(kBase + R"(  - id: 4
    robots: [9]
    start: {x: 0, y: 1}
    target: {x: 1, y: 1}
    cruise_speed: 0.05
)",
                                    "t.yaml");
  EXPECT_EQ(s.robot_count(), 4u);
  EXPECT_EQ(s.all_robots(), (std::vector<RobotId>{1, 2, 3, 9}));
  std::size_t index = 99;
  ASSERT_EQ(s.troop_of(3, &index), &s.troops[0]);
  EXPECT_EQ(index, 2u);
  ASSERT_EQ(s.troop_of(9, &index), &s.troops[1]);
  EXPECT_EQ(index, 0u);
  EXPECT_EQ(s.troop_of(9), &s.troops[1]);
  EXPECT_EQ(s.troop_of(5), nullptr);
  EXPECT_EQ(s.troop(4), &s.troops[1]);
  EXPECT_EQ(s.troop(2), nullptr);
  EXPECT_TRUE(s.troops[1].formation.slots.empty());  // a lone robot needs no formation
}

TEST(ScenarioModel, PosesRotateWithTheRouteHeading) {
  Scenario s;
  TroopSpec t;
  t.robots = {1, 2, 3};
  t.start = {1.0, 1.0, kPi / 2};
  t.target = {1.0, 3.0};
  t.formation = make_formation("column", 2, 0.1, s.sbc.d);
  EXPECT_NEAR(route_heading(t), kPi / 2, kTol);
  const Pose2 p1 = start_pose(s, t, 1), p2 = start_pose(s, t, 2);
  EXPECT_NEAR(p1.x, 1.0, kTol);
  EXPECT_NEAR(p1.y, 0.9, kTol);
  EXPECT_NEAR(p1.theta, kPi / 2, kTol);
  EXPECT_NEAR(p2.y, 0.8, kTol);
  const Pose2 g2 = goal_pose(s, t, 2);
  EXPECT_NEAR(g2.x, 1.0, kTol);
  EXPECT_NEAR(g2.y, 2.8, kTol);
  EXPECT_NEAR(g2.theta, kPi / 2, kTol);

  // The goal heading follows the route even when the start heading differs.
  t.start.theta = 0.0;
  EXPECT_NEAR(goal_pose(s, t, 0).theta, kPi / 2, kTol);
  const Pose2 g1 = goal_pose(s, t, 1);
  EXPECT_NEAR(g1.x, 1.0, kTol);
  EXPECT_NEAR(g1.y, 2.9, kTol);
  EXPECT_NEAR(start_pose(s, t, 1).x, 0.9, kTol);  // start slot uses the start heading
}

TEST(ScenarioLoader, HeadingDefaultsTowardTarget) {
  const Scenario s =
      parse_scenario(with("target: {x: 1, y: 0}", "target: {x: -1, y: 1}"), "t.yaml");
  EXPECT_NEAR(s.troops[0].start.theta, std::atan2(1.0, -1.0), kTol);
  const Scenario h = parse_scenario(with("{x: 0, y: 0}", "{x: 0, y: 0, heading: 0.5}"), "t.yaml");
  EXPECT_NEAR(h.troops[0].start.theta, 0.5, kTol);
}

TEST(ScenarioLoader, OverridesReachTheScenario) {
  const Scenario s = parse_scenario(R"(name: full
dt: 0.02
time_limit: 60
domain: 232
seed: 18446744073709551615
robot: {body_radius: 0.03, half_axle: 0.02, wheel_speed_max: 0.2, v_min: 0.01}
control:
  sbc: {a1: 2, a2: 3, d: 0.04}
  frenet: {k1: 1.5, k2: 2.5, gamma: 0.5, theta_a: 1.5707963267948966, k_delta: 10}
sensing: {ray_range: 0.2, d_avoid: 0.01}
energy: {p_idle: 0, k_m: 0, e0: 100}
method: {arrive_radius: 0.05, arrive_speed: 0.002, final_gain: 1, r_proximity: 0.2}
troops:
  - id: 1
    robots: [1, 2, 3]
    start: {x: -1, y: 0, heading: 0}
    target: {x: 1, y: 0}
    cruise_speed: +0.1e0
    formation:
      shape: custom
      slots:
        - {l: 0.15, psi: 2.4}
        - {l: 0.15, psi: -2.4}
)",
                                    "t.yaml");
  EXPECT_EQ(s.name, "full");
  EXPECT_DOUBLE_EQ(s.dt, 0.02);
  EXPECT_DOUBLE_EQ(s.time_limit, 60);
  EXPECT_EQ(s.domain, 232u);
  EXPECT_EQ(s.seed, 18446744073709551615ull);
  EXPECT_DOUBLE_EQ(s.drive.body_radius, 0.03);
  EXPECT_DOUBLE_EQ(s.drive.half_axle, 0.02);
  EXPECT_DOUBLE_EQ(s.drive.wheel_speed_max, 0.2);
  EXPECT_DOUBLE_EQ(s.drive.v_max, 0.2);  // defaults to wheel_speed_max
  EXPECT_DOUBLE_EQ(s.drive.v_min, 0.01);
  EXPECT_DOUBLE_EQ(s.sbc.a1, 2);
  EXPECT_DOUBLE_EQ(s.sbc.a2, 3);
  EXPECT_DOUBLE_EQ(s.sbc.d, 0.04);
  EXPECT_DOUBLE_EQ(s.frenet.k1, 1.5);
  EXPECT_DOUBLE_EQ(s.frenet.k2, 2.5);
  EXPECT_DOUBLE_EQ(s.frenet.gamma, 0.5);
  EXPECT_DOUBLE_EQ(s.frenet.theta_a, kPi / 2);
  EXPECT_DOUBLE_EQ(s.frenet.k_delta, 10);
  EXPECT_DOUBLE_EQ(s.avoidance.ray_range, 0.2);
  EXPECT_DOUBLE_EQ(s.avoidance.d_avoid, 0.01);
  EXPECT_DOUBLE_EQ(s.energy.p_idle, 0);
  EXPECT_DOUBLE_EQ(s.energy.k_m, 0);
  EXPECT_DOUBLE_EQ(s.energy.e0, 100);
  EXPECT_DOUBLE_EQ(s.method.arrive_radius, 0.05);
  EXPECT_DOUBLE_EQ(s.method.arrive_speed, 0.002);
  EXPECT_DOUBLE_EQ(s.method.final_gain, 1);
  EXPECT_DOUBLE_EQ(s.method.r_proximity, 0.2);
  ASSERT_EQ(s.troops.size(), 1u);
  const TroopSpec& t = s.troops[0];
  EXPECT_EQ(t.id, 1u);
  EXPECT_DOUBLE_EQ(t.cruise_speed, 0.1);
  EXPECT_EQ(t.formation.shape, "custom");
  ASSERT_EQ(t.formation.slots.size(), 2u);
  EXPECT_EQ(t.formation.slots[1], (Slot{0.15, -2.4}));
  // The custom slot is measured to the control point, d = 0.04 ahead of the axle.
  const Pose2 p = start_pose(s, t, 1);
  EXPECT_NEAR(p.x, -1 + 0.15 * std::cos(2.4) - 0.04, kTol);
  EXPECT_NEAR(p.y, 0.15 * std::sin(2.4), kTol);
}

TEST(ScenarioLoader, ExplicitVmaxIsKept) {
  const Scenario s = parse_scenario(with("name: t\n", "name: t\nrobot: {v_max: 0.1}\n"), "t.yaml");
  EXPECT_DOUBLE_EQ(s.drive.v_max, 0.1);
  EXPECT_DOUBLE_EQ(s.drive.wheel_speed_max, 0.129);
}

// ------------------------------------------------------------ error format ---

TEST(ScenarioLoader, ErrorFormat) {
  ScenarioError e{"a.yaml", 3, 7, "troops[1].formation.spacing", "expected a number > 0 (m)"};
  EXPECT_EQ(e.format(), "a.yaml:3:7: troops[1].formation.spacing: expected a number > 0 (m)");
  ScenarioInvalid all({e, ScenarioError{"a.yaml", 4, 1, "dt", "x"}});
  EXPECT_STREQ(all.what(),
               "a.yaml:3:7: troops[1].formation.spacing: expected a number > 0 (m)\n"
               "a.yaml:4:1: dt: x");
  EXPECT_EQ(all.errors().size(), 2u);
}

// ------------------------------------------------------------ coordinator ---

// Line 2 is free for the key under test.
const std::string kTwoLoneRobots = R"(name: t

troops:
  - {id: 1, robots: [1], start: {x: 0, y: 0}, target: {x: 1, y: 0}, cruise_speed: 0.08}
  - {id: 2, robots: [2], start: {x: 0, y: 1}, target: {x: 1, y: 1}, cruise_speed: 0.08}
)";
const std::string kThirdLoneRobot =
    "  - {id: 3, robots: [3], start: {x: 0, y: 2}, target: {x: 1, y: 2}, cruise_speed: 0.08}\n";

Scenario with_coordinator(const std::string& value, bool third = false) {
  std::string text = with("\n\n", "\ncoordinator: " + value + "\n", kTwoLoneRobots);
  if (third) text += kThirdLoneRobot;
  return parse_scenario(text, "t.yaml");
}

TEST(ScenarioCoordinator, DefaultIsAutoAndRunsOneForMoreThanTwoTroops) {
  const Scenario two = parse_scenario(kTwoLoneRobots, "t.yaml");
  EXPECT_EQ(two.coordinator, CoordinatorMode::automatic);
  EXPECT_FALSE(wants_coordinator(two));
  const Scenario three = parse_scenario(kTwoLoneRobots + kThirdLoneRobot, "t.yaml");
  EXPECT_EQ(three.coordinator, CoordinatorMode::automatic);
  EXPECT_TRUE(wants_coordinator(three));
}

TEST(ScenarioCoordinator, OnAndOffOverrideTheTroopCount) {
  EXPECT_EQ(with_coordinator("auto").coordinator, CoordinatorMode::automatic);
  EXPECT_FALSE(wants_coordinator(with_coordinator("auto")));
  EXPECT_TRUE(wants_coordinator(with_coordinator("auto", true)));
  // on and off are YAML 1.1 booleans; the loader reads them as the words.
  EXPECT_EQ(with_coordinator("on").coordinator, CoordinatorMode::on);
  EXPECT_TRUE(wants_coordinator(with_coordinator("on")));
  EXPECT_EQ(with_coordinator("off", true).coordinator, CoordinatorMode::off);
  EXPECT_FALSE(wants_coordinator(with_coordinator("off", true)));
  EXPECT_EQ(with_coordinator("\"off\"").coordinator, CoordinatorMode::off);
}

TEST(ScenarioCoordinator, NamesRoundTrip) {
  for (const auto m : {CoordinatorMode::automatic, CoordinatorMode::on, CoordinatorMode::off})
    EXPECT_EQ(parse_coordinator_mode(to_string(m)), m);
  EXPECT_STREQ(to_string(CoordinatorMode::automatic), "auto");
  EXPECT_EQ(parse_coordinator_mode("automatic"), std::nullopt);
  EXPECT_EQ(parse_coordinator_mode("true"), std::nullopt);
  EXPECT_EQ(parse_coordinator_mode(""), std::nullopt);
}

TEST(ScenarioCoordinator, BadValuesAreLocated) {
  const auto bad = [](const std::string& value) {
    return only_error(with("\n\n", "\ncoordinator: " + value + "\n", kTwoLoneRobots));
  };
  EXPECT_EQ(bad("maybe").format(),
            "t.yaml:2:14: coordinator: expected one of auto, on, off, got 'maybe'");
  EXPECT_CONTAINS(bad("yes").message, "got 'yes'");
  EXPECT_CONTAINS(bad("1").message, "got 1");
  EXPECT_CONTAINS(bad("[on]").message, "got a list");
  const auto empty = bad("");
  EXPECT_EQ(empty.key, "coordinator");
  EXPECT_CONTAINS(empty.message, "got nothing");
}

// --------------------------------------------------------- the whole file ---

TEST(ScenarioLoader, EmptyFileIsAnErrorAt1_1) {
  for (const std::string text : {"", "\n\n", "# only a comment\n", "~\n"}) {
    const auto e = only_error(text);
    EXPECT_EQ(e.line, 1) << text;
    EXPECT_EQ(e.column, 1) << text;
    EXPECT_CONTAINS(e.format(), "t.yaml:1:1: empty scenario: expected a map");
  }
}

TEST(ScenarioLoader, NonMapTopLevelIsAnErrorAt1_1) {
  const auto list = only_error("\n- name: t\n- troops: []\n");
  EXPECT_EQ(list.line, 1);
  EXPECT_EQ(list.column, 1);
  EXPECT_CONTAINS(list.message, "at the top level, got a list");
  const auto scalar = only_error("hello\n");
  EXPECT_EQ(scalar.format(),
            "t.yaml:1:1: expected a map with at least the keys name and troops (see "
            "docs/scenario.md) at the top level, got 'hello'");
}

TEST(ScenarioLoader, YamlSyntaxErrorIsLocated) {
  const auto e = only_error("name: t\ntroops: [1, 2\n");
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.column, 1);
  EXPECT_TRUE(e.key.empty());
  EXPECT_CONTAINS(e.message, "YAML syntax error: end of sequence flow not found");
  const auto indent = only_error("name: t\n  dt: 1\n");
  EXPECT_EQ(indent.line, 2);
  EXPECT_CONTAINS(indent.message, "YAML syntax error");
}

TEST(ScenarioLoader, DeepNestingIsASyntaxErrorNotACrash) {
  const auto e = only_error("name: " + std::string(100000, '['));
  EXPECT_CONTAINS(e.message, "YAML syntax error");
}

TEST(ScenarioLoader, SecondDocumentIsRejected) {
  const auto e = only_error(kBase + "---\nname: other\n");
  EXPECT_EQ(e.line, 10);
  EXPECT_CONTAINS(e.message, "a single YAML document");
}

TEST(ScenarioLoader, UnreadableFile) {
  const std::string missing = "/nonexistent-shoal-dir/none.yaml";
  try {
    load_scenario_file(missing);
    FAIL() << "loaded a missing file";
  } catch (const ScenarioInvalid& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    EXPECT_EQ(e.errors()[0].file, missing);
    EXPECT_EQ(e.errors()[0].line, 0);
    EXPECT_EQ(e.errors()[0].format(),
              missing + ": cannot read the file: No such file or directory");
  }
  const std::string dir = testing::TempDir();
  try {
    read_text_file(dir);
    FAIL() << "read a directory";
  } catch (const ScenarioInvalid& e) {
    EXPECT_CONTAINS(std::string(e.what()), "it is a directory");
  }
}

TEST(ScenarioLoader, FileNameAppearsInErrors) {
  const std::string path = testing::TempDir() + "/shoal_bad_scenario_" +
                           std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                           ".yaml";
  {
    std::ofstream out(path);
    out << with("cruise_speed: 0.08", "cruise_speed: 0");
  }
  try {
    load_scenario_file(path);
    FAIL() << "accepted cruise_speed 0";
  } catch (const ScenarioInvalid& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    EXPECT_EQ(e.errors()[0].format(),
              path +
                  ":7:19: troops[0].cruise_speed: expected a number > 0 and <= v_max (m/s), "
                  "got 0");
  }
  std::filesystem::remove(path);
}

TEST(ScenarioLoader, MultipleErrorsAreAllReportedInFileOrder) {
  const std::string text = R"(name: t
dt: -1
troops:
  - id: 1
    robots: [1, 2, 3]
    start: {x: 0, y: 0}
    target: {x: 1, y: 0}
    cruise_speed: fast
    formation: {shape: wedge, spacing: 0.12, colour: red}
colour: blue
)";
  try {
    parse_scenario(text, "t.yaml");
    FAIL() << "accepted";
  } catch (const ScenarioInvalid& e) {
    const auto& errors = e.errors();
    ASSERT_EQ(errors.size(), 4u) << joined(errors);
    EXPECT_EQ(errors[0].format(), "t.yaml:2:5: dt: expected a number in [0.001, 1] (s), got -1");
    EXPECT_EQ(errors[1].format(),
              "t.yaml:8:19: troops[0].cruise_speed: expected a number > 0 and <= v_max (m/s), "
              "got 'fast'");
    EXPECT_EQ(errors[2].key, "troops[0].formation.colour");
    EXPECT_EQ(errors[2].line, 9);
    EXPECT_EQ(errors[2].column, 46);
    EXPECT_EQ(errors[3].key, "colour");
    EXPECT_EQ(errors[3].line, 10);
    EXPECT_EQ(std::string(e.what()), joined(errors).substr(0, joined(errors).size() - 1));
  }
}

// ------------------------------------------------------------ missing keys ---

TEST(ScenarioLoader, MissingRequiredKeyIsReportedAtItsMap) {
  const auto e = only_error(with("    cruise_speed: 0.08\n", ""));
  EXPECT_EQ(e.format(),
            "t.yaml:3:5: troops[0].cruise_speed: missing required key: expected a number > 0 and "
            "<= v_max (m/s)");
}

TEST(ScenarioLoader, EveryRequiredKeyIsChecked) {
  EXPECT_EQ(only_error(with("name: t\n", "")).key, "name");
  EXPECT_EQ(only_error("name: t\n").key, "troops");
  EXPECT_EQ(only_error(with("- id: 1\n    robots", "- robots")).key, "troops[0].id");
  EXPECT_EQ(only_error(with("    robots: [1, 2, 3]\n", "")).key, "troops[0].robots");
  EXPECT_EQ(only_error(with("    start: {x: 0, y: 0}\n", "")).key, "troops[0].start");
  EXPECT_EQ(only_error(with("    target: {x: 1, y: 0}\n", "")).key, "troops[0].target");
  EXPECT_EQ(only_error(with("{x: 0, y: 0}", "{y: 0}")).key, "troops[0].start.x");
  EXPECT_EQ(only_error(with("{x: 1, y: 0}", "{x: 1}")).key, "troops[0].target.y");
  EXPECT_EQ(only_error(with("shape: wedge, ", "")).key, "troops[0].formation.shape");
}

TEST(ScenarioLoader, FormationRequiredForSeveralRobots) {
  const auto e = only_error(with("    formation: {shape: wedge, spacing: 0.12}\n", ""));
  EXPECT_EQ(e.key, "troops[0].formation");
  EXPECT_EQ(e.line, 3);
  EXPECT_CONTAINS(e.message, "missing required key");
  EXPECT_CONTAINS(e.message, "3 robots");
}

// -------------------------------------------------------------- wrong type ---

TEST(ScenarioLoader, StringWhereNumberExpected) {
  const auto e = only_error(with("spacing: 0.12", "spacing: wide"));
  EXPECT_EQ(e.format(),
            "t.yaml:8:40: troops[0].formation.spacing: expected a number in (0, 1000] (m), got "
            "'wide'");
  const auto quoted = only_error(with("cruise_speed: 0.08", "cruise_speed: \"0.08\""));
  EXPECT_EQ(quoted.key, "troops[0].cruise_speed");
  EXPECT_CONTAINS(quoted.message, "got the string \"0.08\"");
  EXPECT_CONTAINS(only_error(with("name: t\n", "name: t\ndt: true\n")).message, "got 'true'");
  EXPECT_CONTAINS(only_error(with("name: t\n", "name: t\ndt:\n")).message, "got nothing");
}

TEST(ScenarioLoader, MapWhereListExpected) {
  const auto e = only_error(with("robots: [1, 2, 3]", "robots: {a: 1}"));
  EXPECT_EQ(e.key, "troops[0].robots");
  EXPECT_EQ(e.line, 4);
  EXPECT_EQ(e.column, 13);
  EXPECT_CONTAINS(e.message, "expected a non-empty list of robot ids");
  EXPECT_CONTAINS(e.message, "got a map");
  const auto troops = only_error("name: t\ntroops: {id: 1}\n");
  EXPECT_EQ(troops.key, "troops");
  EXPECT_CONTAINS(troops.message, "got a map");
  const auto slots =
      only_error(with("{shape: wedge, spacing: 0.12}", "{shape: custom, slots: {l: 1}}"));
  EXPECT_EQ(slots.key, "troops[0].formation.slots");
  EXPECT_CONTAINS(slots.message, "expected a list of {l, psi}, got a map");
}

TEST(ScenarioLoader, ListWhereMapExpected) {
  const auto e = only_error(with("start: {x: 0, y: 0}", "start: [0, 0]"));
  EXPECT_EQ(e.key, "troops[0].start");
  EXPECT_CONTAINS(e.message, "expected a point map (keys: x, y, heading)");
  EXPECT_CONTAINS(e.message, "got a list");
  EXPECT_EQ(only_error(with("name: t\n", "name: t\nrobot: 3\n")).key, "robot");
  EXPECT_EQ(only_error(with("name: t\n", "name: t\ncontrol: {sbc: 1}\n")).key, "control.sbc");
  EXPECT_EQ(only_error(with("name: t\n", "name: [t]\n")).key, "name");
}

TEST(ScenarioLoader, NonIntegerIds) {
  const auto e = only_error(with("id: 1", "id: 1.5"));
  EXPECT_EQ(e.format(),
            "t.yaml:3:9: troops[0].id: expected an integer in [1, 4294967295], got 1.5");
  const auto r = only_error(with("[1, 2, 3]", "[1, two, 3]"));
  EXPECT_EQ(r.key, "troops[0].robots[1]");
  EXPECT_EQ(r.column, 17);
  EXPECT_CONTAINS(r.message, "expected an integer in [1, 4294967295], got 'two'");
  EXPECT_EQ(only_error(with("[1, 2, 3]", "[1, -2, 3]")).key, "troops[0].robots[1]");
  EXPECT_CONTAINS(only_error(with("id: 1", "id: 4294967296")).message, "out of range");
  EXPECT_CONTAINS(only_error(with("id: 1", "id: 99999999999999999999999")).message, "out of range");
  EXPECT_EQ(only_error(with("name: t\n", "name: t\nseed: -1\n")).key, "seed");
  EXPECT_EQ(only_error(with("name: t\n", "name: t\ndomain: 233\n")).key, "domain");
  EXPECT_CONTAINS(only_error(with("name: t\n", "name: t\ndomain: 233\n")).message,
                  "an integer in [0, 232]");
}

TEST(ScenarioLoader, NumbersMustBeFinite) {
  for (const std::string bad : {".inf", "-.inf", ".nan", ".NaN", "inf", "nan", "1e999"}) {
    const auto e = only_error(with("x: 0, y: 0", "x: " + bad + ", y: 0"));
    EXPECT_EQ(e.key, "troops[0].start.x") << bad;
    EXPECT_CONTAINS(e.message, "finite");
  }
}

TEST(ScenarioLoader, EmptyValuesAreRejected) {
  EXPECT_CONTAINS(only_error("name: t\ntroops: []\n").message, "got an empty list");
  EXPECT_CONTAINS(only_error(with("[1, 2, 3]", "[]")).message, "got an empty list");
  EXPECT_CONTAINS(only_error(with("name: t", "name: \"\"")).message, "got an empty string");
}

// ------------------------------------------------------------- unknown key ---

TEST(ScenarioLoader, UnknownKeysAtEveryLevel) {
  const auto top = only_error(with("name: t\n", "name: t\nspeed: 1\n"));
  EXPECT_EQ(
      top.format(),
      "t.yaml:2:1: speed: unknown key; expected one of: name, dt, time_limit, "
      "command_watchdog, catch_up, domain, seed, strategy, coordinator, robot, control, sensing, "
      "energy, method, troops, random_troops, generate");
  const auto troop = only_error(with("    cruise_speed", "    colour: red\n    cruise_speed"));
  EXPECT_EQ(troop.key, "troops[0].colour");
  EXPECT_EQ(troop.line, 7);
  EXPECT_EQ(troop.column, 5);
  EXPECT_CONTAINS(troop.message, "id, robots, start, target, cruise_speed, formation");
  const auto sbc = only_error(with("name: t\n", "name: t\ncontrol:\n  sbc: {a1: 1, a3: 2}\n"));
  EXPECT_EQ(sbc.format(), "t.yaml:3:16: control.sbc.a3: unknown key; expected one of: a1, a2, d");
  EXPECT_EQ(only_error(with("{x: 1, y: 0}", "{x: 1, y: 0, heading: 1}")).key,
            "troops[0].target.heading");
  EXPECT_EQ(only_error(with("name: t\n", "name: t\nsensing: {range: 1}\n")).key, "sensing.range");
}

TEST(ScenarioLoader, DuplicateKey) {
  const auto e = only_error(with("name: t\n", "name: t\ndt: 0.1\ndt: 0.2\n"));
  EXPECT_EQ(e.format(), "t.yaml:3:1: dt: duplicate key (first given at line 2)");
}

// ------------------------------------------------ zero or negative values ---

TEST(ScenarioLoader, NonPositiveSpeedsAndSizes) {
  struct Case {
    std::string from, to, key;
  };
  const std::vector<Case> cases = {
      {"name: t\n", "name: t\ndt: 0\n", "dt"},
      {"name: t\n", "name: t\ntime_limit: -5\n", "time_limit"},
      {"name: t\n", "name: t\nrobot: {body_radius: 0}\n", "robot.body_radius"},
      {"name: t\n", "name: t\nrobot: {half_axle: -0.01}\n", "robot.half_axle"},
      {"name: t\n", "name: t\nrobot: {wheel_speed_max: 0}\n", "robot.wheel_speed_max"},
      {"name: t\n", "name: t\nrobot: {v_max: 0}\n", "robot.v_max"},
      {"name: t\n", "name: t\nrobot: {v_min: -0.01}\n", "robot.v_min"},
      {"name: t\n", "name: t\ncontrol: {sbc: {a1: 0}}\n", "control.sbc.a1"},
      {"name: t\n", "name: t\ncontrol: {sbc: {d: 0}}\n", "control.sbc.d"},
      {"name: t\n", "name: t\ncontrol: {frenet: {k_delta: -1}}\n", "control.frenet.k_delta"},
      {"name: t\n", "name: t\ncontrol: {frenet: {theta_a: 0}}\n", "control.frenet.theta_a"},
      {"name: t\n", "name: t\ncontrol: {frenet: {theta_a: 1.6}}\n", "control.frenet.theta_a"},
      {"name: t\n", "name: t\nsensing: {ray_range: 0}\n", "sensing.ray_range"},
      {"name: t\n", "name: t\nsensing: {d_avoid: 0}\n", "sensing.d_avoid"},
      {"name: t\n", "name: t\nenergy: {p_idle: -1}\n", "energy.p_idle"},
      {"name: t\n", "name: t\nenergy: {e0: 0}\n", "energy.e0"},
      {"name: t\n", "name: t\nmethod: {arrive_radius: 0}\n", "method.arrive_radius"},
      {"name: t\n", "name: t\nmethod: {r_proximity: -0.1}\n", "method.r_proximity"},
      {"cruise_speed: 0.08", "cruise_speed: -0.08", "troops[0].cruise_speed"},
      {"spacing: 0.12", "spacing: 0", "troops[0].formation.spacing"},
      {"{shape: wedge, spacing: 0.12}", "{shape: custom, slots: [{l: 0, psi: 2}, {l: 1, psi: 3}]}",
       "troops[0].formation.slots[0].l"},
  };
  for (const auto& c : cases) {
    const auto e = only_error(with(c.from, c.to));
    EXPECT_EQ(e.key, c.key) << c.to;
    EXPECT_CONTAINS(e.message, "expected a number");
    EXPECT_GT(e.line, 0) << c.to;
  }
}

TEST(ScenarioLoader, VminMustBeBelowVmax) {
  const auto e = only_error(with("name: t\n", "name: t\nrobot: {v_max: 0.1, v_min: 0.1}\n"));
  EXPECT_EQ(e.key, "robot.v_min");
  EXPECT_CONTAINS(e.message, "v_min < v_max");
  // With the default v_min, the v_max that is too low is blamed.
  const auto low = only_error(with("cruise_speed: 0.08", "cruise_speed: 0.01",
                                   with("name: t\n", "name: t\nrobot: {v_max: 0.01}\n")));
  EXPECT_EQ(low.key, "robot.v_max");
}

TEST(ScenarioLoader, DAvoidMustBeBelowRayRange) {
  const auto e =
      only_error(with("name: t\n", "name: t\nsensing: {ray_range: 0.02, d_avoid: 0.02}\n"));
  EXPECT_EQ(e.key, "sensing.d_avoid");
  EXPECT_CONTAINS(e.message, "d_avoid < ray_range");
}

TEST(ScenarioLoader, CruiseSpeedAboveVmax) {
  const auto e = only_error(with("cruise_speed: 0.08", "cruise_speed: 0.2"));
  EXPECT_EQ(e.format(),
            "t.yaml:7:19: troops[0].cruise_speed: expected a number > 0 and <= v_max = 0.129 m/s, "
            "got 0.2");
  const auto own = only_error(with("name: t\n", "name: t\nrobot: {v_max: 0.05}\n"));
  EXPECT_EQ(own.key, "troops[0].cruise_speed");
  EXPECT_CONTAINS(own.message, "v_max = 0.05 m/s");
}

// ------------------------------------------------------------- duplicates ---

const std::string kTwoTroops = kBase + R"(  - id: 2
    robots: [4, 5]
    start: {x: 0, y: 1}
    target: {x: 1, y: 1}
    cruise_speed: 0.08
    formation: {shape: line, spacing: 0.12}
)";

TEST(ScenarioLoader, DuplicateTroopId) {
  const auto e = only_error(with("- id: 2", "- id: 1", kTwoTroops));
  EXPECT_EQ(
      e.format(),
      "t.yaml:9:9: troops[1].id: duplicate troop id 1 (first used by troops[0].id at line 3)");
}

TEST(ScenarioLoader, DuplicateRobotIdPointsAtTheSecond) {
  const auto e = only_error(with("[4, 5]", "[4, 2]", kTwoTroops));
  EXPECT_EQ(e.format(),
            "t.yaml:10:17: troops[1].robots[1]: duplicate robot id 2 (first used by "
            "troops[0].robots[1] at line 4); robot ids must be unique across the scenario");
  const auto same = only_error(with("[1, 2, 3]", "[1, 2, 1]"));
  EXPECT_EQ(same.key, "troops[0].robots[2]");
  EXPECT_EQ(same.column, 20);
  EXPECT_CONTAINS(same.message, "first used by troops[0].robots[0]");
}

// ----------------------------------------------------------------- route ---

TEST(ScenarioLoader, TargetEqualToStart) {
  const auto e = only_error(with("target: {x: 1, y: 0}", "target: {x: 0.0005, y: 0}"));
  EXPECT_EQ(e.key, "troops[0].target");
  EXPECT_EQ(e.line, 6);
  EXPECT_EQ(e.column, 13);
  EXPECT_CONTAINS(e.message, "at least 1 mm from start (0, 0)");
}

// ------------------------------------------------------------- formation ---

TEST(ScenarioLoader, OverlappingCustomSlotsNameTheRobots) {
  const auto e = only_error(with("{shape: wedge, spacing: 0.12}",
                                 "\n      shape: custom\n      slots:\n"
                                 "        - {l: 0.15, psi: 2.4}\n        - {l: 0.16, psi: 2.45}"));
  EXPECT_EQ(e.key, "troops[0].formation.slots[1]");
  EXPECT_EQ(e.line, 12);
  EXPECT_EQ(e.column, 11);
  EXPECT_CONTAINS(e.message, "robots 2 and 3 overlap");
  EXPECT_CONTAINS(e.message, "2*body_radius + 2*d_avoid = 0.114 m");
}

TEST(ScenarioLoader, OverlappingLeaderAndFollower) {
  const auto e =
      only_error(with("{shape: wedge, spacing: 0.12}",
                      "{shape: custom, slots: [{l: 0.08, psi: 3.14159}, {l: 0.2, psi: -2.5}]}"));
  EXPECT_EQ(e.key, "troops[0].formation.slots[0]");
  EXPECT_CONTAINS(e.message, "robots 1 and 2 overlap: axles 0.11 m apart");
}

TEST(ScenarioLoader, TightWedgeOverlaps) {
  const auto e = only_error(with("spacing: 0.12", "spacing: 0.05"));
  EXPECT_EQ(e.key, "troops[0].formation.spacing");
  EXPECT_EQ(e.line, 8);
  EXPECT_CONTAINS(e.message, "robots 1 and 2");
  EXPECT_CONTAINS(e.message, "robots 1 and 3");
  EXPECT_CONTAINS(e.message, "0.114 m");
}

TEST(ScenarioLoader, DisconnectedFormationNamesTheCutOffRobots) {
  const auto wide = only_error(with("spacing: 0.12", "spacing: 0.3"));
  EXPECT_EQ(wide.key, "troops[0].formation.spacing");
  EXPECT_CONTAINS(wide.message, "robots 2, 3 are cut off from leader 1");
  EXPECT_CONTAINS(wide.message, "2*r_proximity = 0.24 m");

  const auto one = only_error(with(
      "robots: [1, 2, 3]\n", "robots: [1, 2, 3, 4]\n",
      with("{shape: wedge, spacing: 0.12}",
           "{shape: custom, slots: [{l: 0.18, psi: 2.4}, {l: 0.18, psi: -2.4}, {l: 1, psi: 3}]}")));
  EXPECT_EQ(one.key, "troops[0].formation.slots");
  EXPECT_CONTAINS(one.message, "robot 4 is cut off from leader 1");
}

TEST(ScenarioLoader, CustomSlotCountMustBeRobotsMinusOne) {
  const auto e = only_error(
      with("{shape: wedge, spacing: 0.12}", "{shape: custom, slots: [{l: 0.15, psi: 2.4}]}"));
  EXPECT_EQ(e.key, "troops[0].formation.slots");
  EXPECT_EQ(e.line, 8);
  EXPECT_EQ(e.column, 39);
  EXPECT_CONTAINS(e.message, "expected exactly 2 slots");
  EXPECT_CONTAINS(e.message, "got 1");
}

TEST(ScenarioLoader, SpacingAndSlotsBelongToTheirShapes) {
  const auto spacing = only_error(
      with("{shape: wedge, spacing: 0.12}",
           "{shape: custom, spacing: 0.1, slots: [{l: 0.15, psi: 2.4}, {l: 0.15, psi: -2.4}]}"));
  EXPECT_EQ(spacing.key, "troops[0].formation.spacing");
  EXPECT_CONTAINS(spacing.message, "not allowed with shape custom");
  const auto slots =
      only_error(with("spacing: 0.12}", "spacing: 0.12, slots: [{l: 0.15, psi: 2.4}]}"));
  EXPECT_EQ(slots.key, "troops[0].formation.slots");
  EXPECT_CONTAINS(slots.message, "only allowed with shape custom");
  const auto no_spacing = only_error(with(", spacing: 0.12", ""));
  EXPECT_EQ(no_spacing.key, "troops[0].formation.spacing");
  EXPECT_CONTAINS(no_spacing.message, "missing required key");
  const auto no_slots = only_error(with("{shape: wedge, spacing: 0.12}", "{shape: custom}"));
  EXPECT_EQ(no_slots.key, "troops[0].formation.slots");
  EXPECT_CONTAINS(no_slots.message, "missing required key");
}

TEST(ScenarioLoader, UnknownShape) {
  const auto e = only_error(with("shape: wedge", "shape: circle"));
  EXPECT_EQ(e.format(),
            "t.yaml:8:24: troops[0].formation.shape: expected one of wedge, line, column, custom, "
            "got 'circle'");
}

TEST(ScenarioLoader, LineAndColumnShapesLoad) {
  for (const std::string shape : {"line", "column"}) {
    const Scenario s = parse_scenario(with("shape: wedge", "shape: " + shape), "t.yaml");
    EXPECT_EQ(s.troops[0].formation.shape, shape);
    EXPECT_EQ(s.troops[0].formation.slots.size(), 2u);
  }
}

}  // namespace
}  // namespace shoal
