// The scenario model (start and goal poses, look-ups by robot and troop) and
// the values the YAML loader reads: defaults, overrides, the coordinator key.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "formation/formation.h"
#include "geometry/angle.h"
#include "scenario/scenario.h"
#include "scenario/scenario_loader.h"
#include "shipped_scenario.h"
#include "valid_scenario.h"

namespace shoal {
namespace {

using test::kBase;
using test::only_error;
using test::with;

constexpr double kTol = 1e-9;

// ------------------------------------------------------------------ model ---

TEST(ScenarioModel, ShippedOneTroopLoads) {
  const Scenario s = test::shipped_scenario("one-troop");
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

}  // namespace
}  // namespace shoal
