// The scenario loader's errors about troops: duplicate ids, a route that goes
// nowhere, and formations that overlap, fall apart or mix their shapes' keys.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scenario/scenario_loader.h"
#include "valid_scenario.h"

namespace shoal {
namespace {

using test::kBase;
using test::only_error;
using test::with;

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
