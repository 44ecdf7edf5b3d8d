// The seeded random_troops generator, and the shipped scenarios of more than
// two troops.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "epuck.h"
#include "scenario/random_troops.h"
#include "scenario/scenario.h"
#include "scenario/scenario_loader.h"
#include "scenario_compare.h"
#include "scenario_errors.h"

namespace shoal {
namespace {

using test::contains;
using test::errors_of;
using test::expect_same_troops;
using test::joined;
using test::only_error;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "'" << from << "' not in:\n" << text;
    return text;
  }
  return text.replace(at, from.size(), to);
}

std::string load_path(const std::string& name) {
  return std::string(SHOAL_SOURCE_DIR) + "/scenarios/" + name;
}

// ---------------------------------------------------------- random troops ---

const std::string kRandom = R"(name: r
seed: 1
random_troops: {count: 8, robots: 3, arena: {width: 4.0, height: 4.0}, cruise_speed: {min: 0.07, max: 0.10}, spacing: 0.12}
)";

std::string random_yaml(std::uint64_t seed, int count = 8, int robots = 3, double side = 4.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "name: r\nseed: %llu\nrandom_troops: {count: %d, robots: %d, arena: {width: %g, "
                "height: %g}, cruise_speed: {min: 0.07, max: 0.10}, spacing: 0.12}\n",
                static_cast<unsigned long long>(seed), count, robots, side, side);
  return buf;
}

TEST(RandomTroops, SameSeedSameTroops) {
  const Scenario a = parse_scenario(kRandom, "a.yaml");
  const Scenario b = parse_scenario(kRandom, "b.yaml");
  ASSERT_EQ(a.troops.size(), 8u);
  expect_same_troops(a, b);
  for (std::uint64_t seed : {2u, 17u, 123456789u})
    expect_same_troops(parse_scenario(random_yaml(seed), "a.yaml"),
                       parse_scenario(random_yaml(seed), "b.yaml"));
}

TEST(RandomTroops, DifferentSeedDifferentTroops) {
  const Scenario a = parse_scenario(random_yaml(1), "t.yaml");
  for (std::uint64_t seed : {2u, 3u, 1000u}) {
    const Scenario b = parse_scenario(random_yaml(seed), "t.yaml");
    ASSERT_EQ(b.troops.size(), a.troops.size());
    for (std::size_t k = 0; k < a.troops.size(); ++k)
      EXPECT_NE(a.troops[k].start, b.troops[k].start) << "seed " << seed << " troop " << k + 1;
  }
}

// Pins the generator's output across machines, compilers and standard
// libraries: a change here changes every random scenario ever shared.
TEST(RandomTroops, SeedOneIsPinned) {
  const Scenario s = parse_scenario(kRandom, "t.yaml");
  const TroopSpec& t = s.troops.at(0);
  EXPECT_EQ(t.start.x, -1.4033573358043883);
  EXPECT_EQ(t.start.y, -1.393658296904231);
  EXPECT_EQ(t.target.x(), 1.3448152204178339);
  EXPECT_EQ(t.target.y(), 0.81888737100430353);
  EXPECT_EQ(t.cruise_speed, 0.080526943413487595);
  EXPECT_NEAR(t.start.theta, 0.67784119229425066, 1e-12);  // atan2: libm may differ by an ulp
  // The last troop, and the draws rejected on the way to it (starts kept off
  // the other troops' targets since the generator checks that).
  const TroopSpec& last = s.troops.at(7);
  EXPECT_EQ(last.start.x, 1.7304499567106684);
  EXPECT_EQ(last.start.y, 0.25435665883351821);
  EXPECT_EQ(last.target.x(), -1.8229731939820719);
  EXPECT_EQ(last.target.y(), -0.82544448649890556);
  EXPECT_EQ(last.cruise_speed, 0.078795485411481986);
  EXPECT_EQ(s.random_rejected, 468u);
}

TEST(RandomTroops, IdsFormationAndHeadingAsWrittenOut) {
  const Scenario s = parse_scenario(kRandom, "t.yaml");
  ASSERT_EQ(s.troops.size(), 8u);
  for (std::size_t k = 0; k < s.troops.size(); ++k) {
    const TroopSpec& t = s.troops[k];
    EXPECT_EQ(t.id, k + 1);
    EXPECT_EQ(t.robots, (std::vector<RobotId>{t.id * 100 + 1, t.id * 100 + 2, t.id * 100 + 3}));
    EXPECT_EQ(t.formation.shape, "wedge");
    EXPECT_EQ(t.formation.slots.size(), 2u);
    EXPECT_DOUBLE_EQ(t.start.theta, route_heading(t));
    EXPECT_GE(t.cruise_speed, 0.07);
    EXPECT_LE(t.cruise_speed, 0.10);
  }
}

// The troops written out by hand (to 17 digits, which round-trip exactly) load
// into the very same Scenario.
TEST(RandomTroops, SameAsTheTroopsWrittenOut) {
  const Scenario g = parse_scenario(kRandom, "t.yaml");
  std::string text = "name: r\nseed: 1\ntroops:\n";
  for (const TroopSpec& t : g.troops) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "  - id: %u\n    robots: [%u, %u, %u]\n    start: {x: %.17g, y: %.17g}\n"
                  "    target: {x: %.17g, y: %.17g}\n    cruise_speed: %.17g\n"
                  "    formation: {shape: wedge, spacing: 0.12}\n",
                  t.id, t.robots[0], t.robots[1], t.robots[2], t.start.x, t.start.y, t.target.x(),
                  t.target.y(), t.cruise_speed);
    text += buf;
  }
  const Scenario w = parse_scenario(text, "w.yaml");
  expect_same_troops(g, w);
  EXPECT_EQ(g.robot_count(), w.robot_count());
  EXPECT_EQ(g.all_robots(), w.all_robots());
}

struct Placed {
  TroopId troop;
  Vec2 at;
};

void check_constraints(const Scenario& s, double side) {
  const double r = s.drive.body_radius;
  const double near = 2 * r + 0.05;
  std::vector<Placed> starts, goals;
  for (const TroopSpec& t : s.troops) {
    EXPECT_GE((t.target - t.start.position()).norm(), kRandomMinRoute) << "troop " << t.id;
    // The route passes near the centre (the target is roughly opposite).
    const Vec2 a = t.start.position(), u = (t.target - a).normalized();
    const double miss = std::abs(a.x() * u.y() - a.y() * u.x());
    EXPECT_LE(miss, 0.15 * side) << "troop " << t.id << " misses the middle";
    for (std::size_t i = 0; i < t.robots.size(); ++i) {
      starts.push_back({t.id, start_pose(s, t, i).position()});
      goals.push_back({t.id, goal_pose(s, t, i).position()});
    }
  }
  for (const auto* set : {&starts, &goals}) {
    for (const Placed& p : *set) {
      EXPECT_LE(std::abs(p.at.x()) + r, side / 2 + 1e-9) << "troop " << p.troop;
      EXPECT_LE(std::abs(p.at.y()) + r, side / 2 + 1e-9) << "troop " << p.troop;
    }
    for (std::size_t i = 0; i < set->size(); ++i) {
      for (std::size_t j = i + 1; j < set->size(); ++j) {
        if ((*set)[i].troop == (*set)[j].troop) continue;
        EXPECT_GE(((*set)[i].at - (*set)[j].at).norm(), near)
            << "troops " << (*set)[i].troop << " and " << (*set)[j].troop
            << (set == &starts ? " start" : " end") << " too close";
      }
    }
  }
}

TEST(RandomTroops, ConstraintsHoldForManySeeds) {
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scenario s = parse_scenario(random_yaml(seed), "t.yaml");
    ASSERT_EQ(s.troops.size(), 8u);
    check_constraints(s, 4.0);
  }
}

TEST(RandomTroops, ConstraintsHoldForOtherSizes) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scenario big = parse_scenario(random_yaml(seed, 4, 7, 5.0), "t.yaml");
    ASSERT_EQ(big.troops.size(), 4u);
    EXPECT_EQ(big.troops[3].robots.back(), 407u);
    check_constraints(big, 5.0);
    const Scenario lone = parse_scenario(random_yaml(seed, 12, 1, 4.0), "t.yaml");
    ASSERT_EQ(lone.troops.size(), 12u);
    EXPECT_TRUE(lone.troops[0].formation.slots.empty());
    check_constraints(lone, 4.0);
  }
}

TEST(RandomTroops, ScenarioParametersReachTheGenerator) {
  // A smaller body and a different control point change the formation, not the draws' rules.
  const Scenario s =
      parse_scenario(replaced(kRandom, "seed: 1\n",
                              "seed: 1\nrobot: {body_radius: 0.03}\ncontrol: {sbc: {d: 0.02}}\n"),
                     "t.yaml");
  ASSERT_EQ(s.troops.size(), 8u);
  check_constraints(s, 4.0);
  const Vec2 follower = start_pose(s, s.troops[0], 1).position() - s.troops[0].start.position();
  EXPECT_NEAR(follower.norm(), 0.12 * std::sqrt(2.0), 1e-9);
}

TEST(RandomTroops, GeneratorDirectly) {
  Scenario s;
  s.seed = 7;
  const RandomTroops p{5, 3, 4.0, 4.0, 0.08, 0.08, 0.12};
  const auto drawn = generate_random_troops(p, s);
  ASSERT_TRUE(drawn.has_value());
  ASSERT_EQ(drawn->troops.size(), 5u);
  EXPECT_EQ(drawn->restarts, 0u);
  EXPECT_EQ(drawn->draws, drawn->rejected + 5);
  for (const TroopSpec& t : drawn->troops) EXPECT_EQ(t.cruise_speed, 0.08);  // min == max
  EXPECT_NEAR(random_troop_radius(p, test::kBodyRadius), std::hypot(0.04, 0.12) + test::kBodyRadius,
              1e-12);
  EXPECT_FALSE(generate_random_troops({100, 3, 4.0, 4.0, 0.08, 0.09, 0.12}, s).has_value());
  EXPECT_FALSE(generate_random_troops({1, 3, 0.2, 4.0, 0.08, 0.09, 0.12}, s).has_value());
  EXPECT_FALSE(generate_random_troops({1, 0, 4.0, 4.0, 0.08, 0.09, 0.12}, s).has_value());
}

// A troop's formation disc (random_troop_radius around the axles' centroid)
// at its start and at its target, from the troops as loaded.
struct Discs {
  TroopId troop;
  Vec2 start, target;
};

std::vector<Discs> discs_of(const Scenario& s) {
  std::vector<Discs> out;
  for (const TroopSpec& t : s.troops) {
    Discs d{t.id, Vec2::Zero(), Vec2::Zero()};
    for (std::size_t i = 0; i < t.robots.size(); ++i) {
      d.start += start_pose(s, t, i).position();
      d.target += goal_pose(s, t, i).position();
    }
    d.start /= static_cast<double>(t.robots.size());
    d.target /= static_cast<double>(t.robots.size());
    out.push_back(d);
  }
  return out;
}

// No troop's start disc within random_start_target_gap of another's target
// disc, and starts and targets kRandomTroopGap apart among themselves; and,
// robot by robot, no robot's start within the robots' clearance (2 body radii +
// 0.05 m) of another troop's robot's goal.
void check_starts_clear_of_targets(const Scenario& s, const RandomTroops& p) {
  const double r = s.drive.body_radius;
  const double radius = random_troop_radius(p, r);
  const double across = random_start_target_gap(r);
  EXPECT_GE(across, 2 * r + 0.05);
  const double eps = 1e-9;  // the centroid through formation_axles' trigonometry
  const std::vector<Discs> d = discs_of(s);
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t j = 0; j < d.size(); ++j) {
      if (i == j) continue;
      EXPECT_GE((d[i].start - d[j].target).norm() - 2 * radius, across - eps)
          << "troop " << d[i].troop << " starts on troop " << d[j].troop << "'s target";
      if (j < i) continue;
      EXPECT_GE((d[i].start - d[j].start).norm() - 2 * radius, kRandomTroopGap - eps)
          << "troops " << d[i].troop << " and " << d[j].troop << " start too close";
      EXPECT_GE((d[i].target - d[j].target).norm() - 2 * radius, kRandomTroopGap - eps)
          << "troops " << d[i].troop << " and " << d[j].troop << " end too close";
    }
  for (const TroopSpec& a : s.troops)
    for (const TroopSpec& b : s.troops) {
      if (a.id == b.id) continue;
      for (std::size_t i = 0; i < a.robots.size(); ++i)
        for (std::size_t j = 0; j < b.robots.size(); ++j)
          EXPECT_GE((start_pose(s, a, i).position() - goal_pose(s, b, j).position()).norm(),
                    2 * r + 0.05)
              << "robot " << a.robots[i] << " starts on robot " << b.robots[j] << "'s goal";
    }
}

TEST(RandomTroops, NoStartOnAnotherTroopsTarget) {
  const RandomTroops eight{8, 3, 4.0, 4.0, 0.07, 0.10, 0.12};
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    SCOPED_TRACE("8 troops, seed " + std::to_string(seed));
    const Scenario s = parse_scenario(random_yaml(seed), "t.yaml");
    ASSERT_EQ(s.troops.size(), 8u);
    check_starts_clear_of_targets(s, eight);
  }
  const RandomTroops twelve{12, 3, 5.0, 5.0, 0.07, 0.10, 0.12};
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    SCOPED_TRACE("12 troops in 5 m x 5 m, seed " + std::to_string(seed));
    const Scenario s = parse_scenario(random_yaml(seed, 12, 3, 5.0), "t.yaml");
    ASSERT_EQ(s.troops.size(), 12u);
    check_starts_clear_of_targets(s, twelve);
  }
}

TEST(RandomTroops, SameSeedSameTroopsAndSameRejectedCount) {
  for (std::uint64_t seed : {1u, 2u, 3u, 42u, 199u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Scenario s;
    s.seed = seed;
    const RandomTroops p{12, 3, 5.0, 5.0, 0.07, 0.10, 0.12};
    const auto a = generate_random_troops(p, s);
    const auto b = generate_random_troops(p, s);
    ASSERT_TRUE(a.has_value());
    ASSERT_TRUE(b.has_value());
    EXPECT_EQ(a->draws, b->draws);
    EXPECT_EQ(a->rejected, b->rejected);
    EXPECT_EQ(a->restarts, b->restarts);
    // Every draw is accepted or rejected; the accepted ones are the troops,
    // plus those a restart dropped.
    EXPECT_GE(a->draws, a->rejected + a->troops.size());
    if (a->restarts == 0) {
      EXPECT_EQ(a->draws, a->rejected + a->troops.size());
    }
    Scenario x, y;
    x.troops = a->troops;
    y.troops = b->troops;
    expect_same_troops(x, y);
    // The loader keeps the count with the scenario.
    const Scenario l = parse_scenario(random_yaml(seed, 12, 3, 5.0), "a.yaml");
    EXPECT_EQ(l.random_rejected, a->rejected);
    expect_same_troops(l, x);
  }
  EXPECT_FALSE(load_scenario_file(load_path("four-way.yaml")).random_rejected.has_value());
}

// -------------------------------------------------------- random troops: errors ---

TEST(RandomTroopsErrors, BothOrNeitherOfTroopsAndRandomTroops) {
  const auto neither = only_error("name: r\nseed: 1\n");
  EXPECT_EQ(neither.key, "troops");
  EXPECT_CONTAINS(neither.message, "missing required key");
  EXPECT_CONTAINS(neither.message, "or random_troops");
  const auto both =
      only_error(kRandom +
                 "troops:\n  - {id: 1, robots: [1], start: {x: 0, y: 0}, target: {x: 1, y: 0}, "
                 "cruise_speed: 0.08}\n");
  EXPECT_EQ(both.key, "random_troops");
  EXPECT_EQ(both.line, 3);
  EXPECT_CONTAINS(both.message, "not allowed together with troops");
}

TEST(RandomTroopsErrors, BadCounts) {
  const auto bad = [](const std::string& from, const std::string& to) {
    return only_error(replaced(kRandom, from, to));
  };
  EXPECT_EQ(bad("count: 8", "count: 0").format(),
            "t.yaml:3:24: random_troops.count: expected an integer in [1, 100], got 0 (out of "
            "range)");
  EXPECT_CONTAINS(bad("count: 8", "count: 101").message, "got 101 (out of range)");
  EXPECT_CONTAINS(bad("count: 8", "count: -3").message, "got -3 (out of range)");
  EXPECT_CONTAINS(bad("count: 8", "count: 2.5").message, "expected an integer in [1, 100]");
  EXPECT_CONTAINS(bad("count: 8", "count: eight").message, "got 'eight'");
  const auto robots = bad("robots: 3", "robots: 0");
  EXPECT_EQ(robots.key, "random_troops.robots");
  EXPECT_CONTAINS(robots.message, "expected an integer in [1, 64], got 0 (out of range)");
  EXPECT_EQ(bad("robots: 3", "robots: 65").key, "random_troops.robots");
}

TEST(RandomTroopsErrors, BadArenaSpeedsAndSpacing) {
  const auto bad = [](const std::string& from, const std::string& to) {
    return only_error(replaced(kRandom, from, to));
  };
  EXPECT_EQ(bad("width: 4.0", "width: -4").key, "random_troops.arena.width");
  EXPECT_EQ(bad("width: 4.0, ", "").key, "random_troops.arena.width");
  EXPECT_EQ(bad("width: 4.0", "width: 4.0, depth: 4").key, "random_troops.arena.depth");
  const auto inverted = bad("max: 0.10", "max: 0.06");
  EXPECT_EQ(inverted.key, "random_troops.cruise_speed.max");
  EXPECT_EQ(inverted.message, "expected max >= min = 0.07 m/s, got 0.06");
  const auto fast = bad("max: 0.10", "max: 0.2");
  EXPECT_CONTAINS(fast.message, "<= v_max = 0.129 m/s, got 0.2");
  const auto slow_robots =
      only_error(replaced(kRandom, "seed: 1\n", "seed: 1\nrobot: {v_max: 0.09}\n"));
  EXPECT_EQ(slow_robots.key, "random_troops.cruise_speed.max");
  EXPECT_EQ(bad("min: 0.07", "min: 0").key, "random_troops.cruise_speed.min");
  EXPECT_EQ(bad(", spacing: 0.12", "").key, "random_troops.spacing");
  const auto tight = bad("spacing: 0.12", "spacing: 0.05");
  EXPECT_EQ(tight.key, "random_troops.spacing");
  EXPECT_CONTAINS(tight.message, "slots overlap");
  EXPECT_CONTAINS(bad("spacing: 0.12", "spacing: 0.5").message, "formation is not connected");
  EXPECT_EQ(bad("spacing: 0.12", "spacing: 0.12, shape: line").key, "random_troops.shape");
  EXPECT_CONTAINS(only_error("name: r\nrandom_troops: [8]\n").message,
                  "expected a random_troops map (keys: count, robots, arena, cruise_speed, "
                  "spacing), got a list");
}

TEST(RandomTroopsErrors, ArenaTooSmallOrTooCrowded) {
  const auto small = only_error(replaced(kRandom, "width: 4.0", "width: 0.3"));
  EXPECT_EQ(small.key, "random_troops.arena");
  EXPECT_CONTAINS(small.message, "expected an arena at least 0.326982 m wide and high");
  const auto crowded = only_error(replaced(kRandom, "count: 8", "count: 60"));
  EXPECT_EQ(crowded.key, "random_troops");
  EXPECT_EQ(crowded.line, 3);
  EXPECT_CONTAINS(crowded.message, "cannot place 60 troops in a 4 x 4 m arena from seed 1");
  EXPECT_CONTAINS(crowded.message, "0.5 m clear of the others");
  // The routes alone cannot be 1.5 m long in a 1 m arena.
  EXPECT_CONTAINS(
      only_error(replaced(replaced(kRandom, "width: 4.0", "width: 1"), "height: 4.0", "height: 1"))
          .message,
      "on a route of at least 1.5 m");
}

TEST(RandomTroopsErrors, EveryMistakeIsReportedOnce) {
  const auto errors = errors_of(
      "name: r\nrandom_troops: {count: 0, robots: 3, arena: {width: 4, height: 4}, "
      "cruise_speed: {min: 0.07, max: 0.10}, spacing: -1}\n");
  ASSERT_EQ(errors.size(), 2u) << joined(errors);
  EXPECT_EQ(errors[0].key, "random_troops.count");
  EXPECT_EQ(errors[1].key, "random_troops.spacing");
}

// ------------------------------------------------------ shipped scenarios ---

TEST(ShippedMultiTroop, FourWayMeetsAtTheCrossroads) {
  const Scenario s = load_scenario_file(load_path("four-way.yaml"));
  ASSERT_EQ(s.troops.size(), 4u);
  EXPECT_TRUE(wants_coordinator(s));
  std::vector<double> speeds;
  for (const TroopSpec& t : s.troops) {
    ASSERT_EQ(t.robots.size(), 3u);
    EXPECT_NEAR(t.start.position().norm(), 1.5, 0.1) << "troop " << t.id;
    EXPECT_NEAR(t.target.norm(), 1.5, 0.1) << "troop " << t.id;
    // Straight across: start, centre and target on one line, target opposite.
    EXPECT_NEAR(t.start.position().normalized().dot(t.target.normalized()), -1.0, 1e-9);
    EXPECT_GE(t.cruise_speed, 0.08);
    EXPECT_LE(t.cruise_speed, 0.10);
    for (double v : speeds) EXPECT_NE(v, t.cruise_speed) << "a priority tie";
    speeds.push_back(t.cruise_speed);
  }
  EXPECT_GE(s.time_limit, 150.0);
}

TEST(ShippedMultiTroop, SixRingCrossesTheCentre) {
  const Scenario s = load_scenario_file(load_path("six-ring.yaml"));
  ASSERT_EQ(s.troops.size(), 6u);
  EXPECT_TRUE(wants_coordinator(s));
  for (const TroopSpec& t : s.troops) {
    EXPECT_NEAR(t.start.position().norm(), 1.6, 0.1) << "troop " << t.id;
    EXPECT_NEAR((t.target + t.start.position()).norm(), 0.0, 1e-3) << "troop " << t.id;
  }
  for (std::size_t i = 0; i < s.troops.size(); ++i)
    for (std::size_t j = i + 1; j < s.troops.size(); ++j)
      EXPECT_GT((s.troops[i].start.position() - s.troops[j].start.position()).norm(), 1.0);
}

TEST(ShippedMultiTroop, EightRandomIsDrawnFromSeedOne) {
  const Scenario s = load_scenario_file(load_path("eight-random.yaml"));
  EXPECT_EQ(s.seed, 1u);
  ASSERT_EQ(s.troops.size(), 8u);
  EXPECT_EQ(s.robot_count(), 24u);
  EXPECT_TRUE(wants_coordinator(s));
  check_constraints(s, 4.0);
}

}  // namespace
}  // namespace shoal
