// The scenario's generate section (lanes, head_on_pairs) and the bench
// scenarios built with it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "geometry/angle.h"
#include "scenario/scenario.h"
#include "scenario/scenario_generator.h"
#include "scenario/scenario_loader.h"
#include "scenario_compare.h"
#include "scenario_errors.h"

namespace shoal {
namespace {

using test::errors_of;
using test::expect_same_troops;
using test::joined;
using test::only_error;

std::string bench_path(const std::string& name) {
  return std::string(SHOAL_SOURCE_DIR) + "/bench/scenarios/" + name;
}

std::vector<RobotId> ids(RobotId first, std::size_t n) {
  std::vector<RobotId> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(first + static_cast<RobotId>(i));
  return out;
}

// bench/scenarios/lockstep-28.yaml as it was written out before generate.
const char* const kLockstep28ByHand = R"(name: bench-lockstep-28
dt: 0.05
time_limit: 120

troops:
  - id: 1
    robots: [1, 2, 3, 4, 5, 6, 7]
    start: {x: 0, y: 0, heading: 0}
    target: {x: 1.5, y: 0}
    cruise_speed: 0.08
    formation:
      shape: wedge
      spacing: 0.12
  - id: 2
    robots: [8, 9, 10, 11, 12, 13, 14]
    start: {x: 0, y: 2.5, heading: 0}
    target: {x: 1.5, y: 2.5}
    cruise_speed: 0.08
    formation:
      shape: wedge
      spacing: 0.12
  - id: 3
    robots: [15, 16, 17, 18, 19, 20, 21]
    start: {x: 0, y: 5, heading: 0}
    target: {x: 1.5, y: 5}
    cruise_speed: 0.08
    formation:
      shape: wedge
      spacing: 0.12
  - id: 4
    robots: [22, 23, 24, 25, 26, 27, 28]
    start: {x: 0, y: 7.5, heading: 0}
    target: {x: 1.5, y: 7.5}
    cruise_speed: 0.08
    formation:
      shape: wedge
      spacing: 0.12
)";

TEST(ScenarioGenerator, Lockstep28IsTheTroopsWrittenOutBefore) {
  const Scenario generated = load_scenario_file(bench_path("lockstep-28.yaml"));
  const Scenario by_hand = parse_scenario(kLockstep28ByHand, "by-hand.yaml");
  EXPECT_EQ(generated.name, by_hand.name);
  expect_same_troops(generated, by_hand);
}

TEST(ScenarioGenerator, LockstepSevenAndFourteenAreItsFirstLanes) {
  const Scenario all = parse_scenario(kLockstep28ByHand, "by-hand.yaml");
  for (std::size_t n : {1u, 2u}) {
    const Scenario s =
        load_scenario_file(bench_path("lockstep-" + std::to_string(7 * n) + ".yaml"));
    Scenario first = all;
    first.troops.resize(n);
    expect_same_troops(s, first);
  }
}

const std::string kLanes = R"(name: g
generate:
  - lanes:
      count: 3
      size: 4
      spacing: 1.5
      length: 2
      origin: {x: 1, y: -1}
      heading: 1.5707963267948966
      cruise_speed: 0.09
      formation: {shape: line, spacing: 0.12}
)";

TEST(ScenarioGenerator, LanesStackToTheLeftOfTheHeading) {
  const Scenario s = parse_scenario(kLanes, "t.yaml");
  ASSERT_EQ(s.troops.size(), 3u);
  EXPECT_EQ(s.robot_count(), 12u);
  for (std::size_t k = 0; k < 3; ++k) {
    const TroopSpec& t = s.troops[k];
    EXPECT_EQ(t.id, k + 1);
    EXPECT_EQ(t.robots, ids(static_cast<RobotId>(4 * k + 1), 4));
    // Heading +y: the left is -x.
    EXPECT_NEAR(t.start.x, 1 - 1.5 * static_cast<double>(k), 1e-12);
    EXPECT_NEAR(t.start.y, -1, 1e-12);
    EXPECT_NEAR(t.target.x(), t.start.x, 1e-12);
    EXPECT_NEAR(t.target.y(), 1, 1e-12);
    EXPECT_DOUBLE_EQ(t.start.theta, kPi / 2);
    EXPECT_EQ(t.cruise_speed, 0.09);
    EXPECT_EQ(t.formation.shape, "line");
    EXPECT_EQ(t.formation.slots.size(), 3u);
  }
}

TEST(ScenarioGenerator, OriginAndHeadingDefaultToZero) {
  const Scenario s = parse_scenario(R"(name: g
generate:
  - lanes: {count: 2, size: 1, spacing: 0.5, length: 1, cruise_speed: 0.08}
)",
                                    "t.yaml");
  ASSERT_EQ(s.troops.size(), 2u);
  EXPECT_EQ(s.troops[1].start, (Pose2{0, 0.5, 0}));
  EXPECT_EQ(s.troops[1].target, Vec2(1, 0.5));
}

TEST(ScenarioGenerator, IdsContinueAfterTheLargestWrittenOut) {
  const Scenario s = parse_scenario(R"(name: g
troops:
  - {id: 5, robots: [30], start: {x: 0, y: -2}, target: {x: 1, y: -2}, cruise_speed: 0.08}
  - {id: 2, robots: [9], start: {x: 0, y: -4}, target: {x: 1, y: -4}, cruise_speed: 0.08}
generate:
  - lanes: {count: 2, size: 3, spacing: 1, length: 1, cruise_speed: 0.08,
            formation: {shape: wedge, spacing: 0.12}}
  - head_on_pairs: {pairs: 1, size: 2, gap: 2, origin: {x: 0, y: 5}, cruise_speed: 0.08,
                    formation: {shape: column, spacing: 0.12}}
)",
                                    "t.yaml");
  ASSERT_EQ(s.troops.size(), 6u);
  EXPECT_EQ(s.troops[2].id, 6u);
  EXPECT_EQ(s.troops[2].robots, ids(31, 3));
  EXPECT_EQ(s.troops[3].id, 7u);
  EXPECT_EQ(s.troops[3].robots, ids(34, 3));
  EXPECT_EQ(s.troops[4].id, 8u);
  EXPECT_EQ(s.troops[4].robots, ids(37, 2));
  EXPECT_EQ(s.troops[5].id, 9u);
  EXPECT_EQ(s.troops[5].robots, ids(39, 2));
}

/// The two troops of each pair start `gap` apart on one lane, face each
/// other, and each drives to the other's start.
void expect_facing_pairs(const Scenario& s, double gap, double spacing) {
  ASSERT_EQ(s.troops.size() % 2, 0u);
  for (std::size_t p = 0; 2 * p < s.troops.size(); ++p) {
    const TroopSpec &a = s.troops[2 * p], &b = s.troops[2 * p + 1];
    EXPECT_NEAR((b.start.position() - a.start.position()).norm(), gap, 1e-9);
    EXPECT_NEAR(std::abs(wrap_pi(a.start.theta - b.start.theta)), kPi, 1e-12);
    EXPECT_NEAR(wrap_pi(a.start.theta - route_heading(a)), 0, 1e-12);
    EXPECT_NEAR(wrap_pi(b.start.theta - route_heading(b)), 0, 1e-12);
    EXPECT_NEAR((a.target - b.start.position()).norm(), 0, 1e-9) << "pair " << p;
    EXPECT_NEAR((b.target - a.start.position()).norm(), 0, 1e-9) << "pair " << p;
    if (p == 0) continue;
    const TroopSpec& prev = s.troops[2 * p - 2];
    EXPECT_NEAR((a.start.position() - prev.start.position()).norm(), spacing, 1e-9);
  }
}

TEST(ScenarioGenerator, HeadOnPairsFaceEachOther) {
  const Scenario s = parse_scenario(R"(name: g
generate:
  - head_on_pairs: {pairs: 3, size: 4, gap: 2.4, heading: 0.3, cruise_speed: 0.08,
                    formation: {shape: wedge, spacing: 0.12}}
)",
                                    "t.yaml");
  ASSERT_EQ(s.troops.size(), 6u);
  expect_facing_pairs(s, 2.4, kHeadOnPairSpacing);
  EXPECT_NEAR(s.troops[0].start.x, -1.2 * std::cos(0.3), 1e-12);
  EXPECT_NEAR(s.troops[0].start.theta, 0.3, 1e-12);
}

TEST(ScenarioGenerator, HeadOnLengthCanOvershootTheOtherStart) {
  const Scenario s = parse_scenario(R"(name: g
generate:
  - head_on_pairs: {pairs: 1, size: 1, gap: 2.4, length: 2.6, cruise_speed: 0.08}
)",
                                    "t.yaml");
  ASSERT_EQ(s.troops.size(), 2u);
  EXPECT_NEAR(s.troops[0].target.x(), 1.4, 1e-12);
  EXPECT_NEAR(s.troops[1].target.x(), -1.4, 1e-12);
}

// ------------------------------------------------------- bench scenarios ---

TEST(ScenarioGenerator, BenchScenariosLoad) {
  struct Expect {
    const char* file;
    std::size_t troops, robots;
  };
  for (const Expect& e : {Expect{"lanes-98.yaml", 14, 98}, Expect{"lanes-196.yaml", 28, 196},
                          Expect{"lanes-500.yaml", 10, 500}, Expect{"lanes-2000.yaml", 40, 2000},
                          Expect{"meet-216.yaml", 18, 216}}) {
    const Scenario s = load_scenario_file(bench_path(e.file));
    EXPECT_EQ(s.troops.size(), e.troops) << e.file;
    EXPECT_EQ(s.robot_count(), e.robots) << e.file;
    EXPECT_EQ(s.all_robots(), ids(1, e.robots)) << e.file;
  }
}

TEST(ScenarioGenerator, MeetingSwarmPairsFaceEachOther) {
  const Scenario s = load_scenario_file(bench_path("meet-216.yaml"));
  ASSERT_EQ(s.troops.size(), 18u);
  const double spacing = s.troops[2].start.y - s.troops[0].start.y;
  EXPECT_GE(spacing, kHeadOnPairSpacing);
  expect_facing_pairs(s, (s.troops[1].start.position() - s.troops[0].start.position()).norm(),
                      spacing);
}

// ----------------------------------------------------------------- errors ---

std::string lanes_with(const std::string& keys) {
  return "name: g\ngenerate:\n  - lanes:\n" + keys;
}

const std::string kGood =
    "      count: 4\n      size: 7\n      spacing: 2.5\n      length: 1.5\n"
    "      cruise_speed: 0.08\n      formation: {shape: wedge, spacing: 0.12}\n";

TEST(ScenarioGeneratorErrors, BadCountNamesKeyAndRange) {
  const auto e =
      only_error(lanes_with("      count: 0\n" + kGood.substr(kGood.find("      size"))));
  EXPECT_EQ(e.format(),
            "t.yaml:4:14: generate[0].lanes.count: expected an integer in [1, 4096], got 0 (out "
            "of range)");
  const auto big = only_error(
      lanes_with("      count: 100\n      size: 64\n      spacing: 20\n      length: 1.5\n"
                 "      cruise_speed: 0.08\n      formation: {shape: column, spacing: 0.12}\n"));
  EXPECT_EQ(big.key, "generate[0].lanes");
  EXPECT_EQ(big.line, 4);
  EXPECT_CONTAINS(big.message, "at most 4096 generated robots in all, got 6400");
}

TEST(ScenarioGeneratorErrors, SizeIsBoundedByTheWire) {
  const auto e = only_error(
      lanes_with("      count: 1\n      size: 65\n      spacing: 2.5\n      length: 1.5\n"
                 "      cruise_speed: 0.08\n      formation: {shape: column, spacing: 0.12}\n"));
  EXPECT_EQ(e.key, "generate[0].lanes.size");
  EXPECT_CONTAINS(e.message, "expected an integer in [1, 64], got 65");
}

TEST(ScenarioGeneratorErrors, UnknownAndMissingKeys) {
  const auto unknown = only_error(lanes_with(kGood + "      colour: red\n"));
  EXPECT_EQ(unknown.format(),
            "t.yaml:10:7: generate[0].lanes.colour: unknown key; expected one of: count, size, "
            "spacing, length, origin, heading, cruise_speed, formation");
  const auto missing =
      only_error(lanes_with("      count: 4\n      size: 7\n      spacing: 2.5\n"
                            "      cruise_speed: 0.08\n"
                            "      formation: {shape: wedge, spacing: 0.12}\n"));
  EXPECT_EQ(missing.key, "generate[0].lanes.length");
  EXPECT_EQ(missing.line, 4);
  EXPECT_CONTAINS(missing.message, "missing required key: expected a number in (0, 1000] (m)");
  const auto kind = only_error("name: g\ngenerate:\n  - circle: {count: 2}\n");
  EXPECT_EQ(kind.key, "generate[0].circle");
  EXPECT_CONTAINS(kind.message, "unknown key; expected one of: lanes, head_on_pairs");
}

TEST(ScenarioGeneratorErrors, BadNumbersAreLocated) {
  const auto inf = only_error(lanes_with(kGood + "      heading: .inf\n"));
  EXPECT_EQ(inf.key, "generate[0].lanes.heading");
  EXPECT_CONTAINS(inf.message, "expected a number (rad), got '.inf' (numbers must be finite)");
  const auto gap = only_error(
      "name: g\ngenerate:\n  - head_on_pairs: {pairs: 2, size: 3, gap: -1, cruise_speed: 0.08, "
      "formation: {shape: wedge, spacing: 0.12}}\n");
  EXPECT_EQ(gap.key, "generate[0].head_on_pairs.gap");
  EXPECT_EQ(gap.message, "expected a number in (0, 1000] (m), got -1");
  const auto origin = only_error(lanes_with(kGood + "      origin: {x: 1}\n"));
  EXPECT_EQ(origin.key, "generate[0].lanes.origin.y");
  EXPECT_CONTAINS(origin.message, "missing required key");
}

// A troop key of the block is checked like a written troop's, once for the
// whole block, and pointed at where it is in the file.
TEST(ScenarioGeneratorErrors, TroopKeysAreCheckedOnceAtTheBlock) {
  const auto speed = only_error(
      lanes_with("      count: 4\n      size: 7\n      spacing: 2.5\n      length: 1.5\n"
                 "      cruise_speed: 0.5\n      formation: {shape: wedge, spacing: 0.12}\n"));
  EXPECT_EQ(speed.format(),
            "t.yaml:8:21: generate[0].lanes.cruise_speed: expected a number > 0 and <= v_max = "
            "0.129 m/s, got 0.5");
  const auto spacing = only_error(
      lanes_with("      count: 4\n      size: 7\n      spacing: 2.5\n      length: 1.5\n"
                 "      cruise_speed: 0.08\n      formation: {shape: wedge, spacing: 0.05}\n"));
  EXPECT_EQ(spacing.key, "generate[0].lanes.formation.spacing");
  EXPECT_EQ(spacing.line, 9);
  EXPECT_CONTAINS(spacing.message, "slots overlap: robots 1 and 2");
  const auto no_formation =
      only_error(lanes_with("      count: 4\n      size: 7\n      spacing: 2.5\n      length: 1.5\n"
                            "      cruise_speed: 0.08\n"));
  EXPECT_EQ(no_formation.key, "generate[0].lanes.formation");
  EXPECT_EQ(no_formation.line, 4);
  EXPECT_CONTAINS(no_formation.message, "missing required key");
}

TEST(ScenarioGeneratorErrors, LanesTooCloseForTheFormation) {
  const auto e = only_error(
      lanes_with("      count: 4\n      size: 7\n      spacing: 0.8\n      length: 1.5\n"
                 "      cruise_speed: 0.08\n      formation: {shape: wedge, spacing: 0.12}\n"));
  EXPECT_EQ(e.key, "generate[0].lanes.spacing");
  EXPECT_EQ(e.line, 6);
  EXPECT_CONTAINS(e.message, "expected lanes at least 0.834 m apart");
}

TEST(ScenarioGeneratorErrors, SectionShape) {
  const auto empty = only_error("name: g\ngenerate: []\n");
  EXPECT_EQ(empty.key, "generate");
  EXPECT_CONTAINS(empty.message, "non-empty list of generator blocks");
  const auto both = only_error(
      "name: g\ngenerate:\n  - lanes: {count: 1, size: 1, spacing: 1, length: 1, cruise_speed: "
      "0.08}\n    head_on_pairs: {pairs: 1, size: 1, gap: 1, cruise_speed: 0.08}\n");
  EXPECT_EQ(both.key, "generate[0]");
  EXPECT_CONTAINS(both.message, "one kind of generator per list entry");
  const auto none = only_error("name: g\ngenerate:\n  - {}\n");
  EXPECT_EQ(none.key, "generate[0]");
  EXPECT_CONTAINS(none.message, "expected one of the keys lanes, head_on_pairs");
  const auto random = errors_of(
      "name: g\ngenerate:\n  - lanes: {count: 1, size: 1, spacing: 1, length: 1, cruise_speed: "
      "0.08}\nrandom_troops: {count: 2, robots: 1, arena: {width: 4, height: 4}, "
      "cruise_speed: {min: 0.08, max: 0.08}, spacing: 0.12}\n");
  ASSERT_FALSE(random.empty());
  EXPECT_EQ(random.front().key, "generate") << joined(random);
  EXPECT_CONTAINS(random.front().message, "not allowed together with random_troops");
}

TEST(ScenarioGeneratorErrors, IdsPastTheRange) {
  const auto e = only_error(
      "name: g\ntroops:\n  - {id: 1, robots: [4294967290], start: {x: 0, y: -2}, target: {x: 1, "
      "y: -2}, cruise_speed: 0.08}\ngenerate:\n  - lanes: {count: 2, size: 7, spacing: 2.5, "
      "length: 1, cruise_speed: 0.08, formation: {shape: wedge, spacing: 0.12}}\n");
  EXPECT_EQ(e.key, "generate[0].lanes");
  EXPECT_CONTAINS(e.message, "ids <= 4294967295");
  EXPECT_CONTAINS(e.message, "next robot 4294967291");
}

}  // namespace
}  // namespace shoal
