// The scenario loader's errors about keys and values: a missing or unknown
// key, a value of the wrong type, a zero, negative or out-of-order value.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scenario/scenario_loader.h"
#include "valid_scenario.h"

namespace shoal {
namespace {

using test::only_error;
using test::with;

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

}  // namespace
}  // namespace shoal
