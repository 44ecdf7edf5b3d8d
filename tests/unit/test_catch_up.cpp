// A troop late from giving way makes the time up on its route (method/catch_up.h).
#include <gtest/gtest.h>

#include <vector>

#include "method/catch_up.h"
#include "scenario/scenario_loader.h"

namespace shoal {
namespace {

Scenario one_troop(bool catch_up) {
  Scenario s;
  s.catch_up = catch_up;
  TroopSpec t;
  t.id = 1;
  t.robots = {1};
  t.start = {0, 0, 0};
  t.target = {2, 0};
  t.cruise_speed = 0.05;
  s.troops = {t};
  return s;
}

LocalInfo reaching() {
  LocalInfo p;
  p.mode = TroopMode::reaching;
  return p;
}

TEST(CatchUp, LatenessIsTheTimeNowLessTheTimeToGetThisFarAtCruise) {
  const Scenario s = one_troop(true);
  const TroopSpec& t = s.troops.front();
  // 0.5 m along at 0.05 m/s is 10 s of driving: at tick 300 (15 s) it is 5 s late.
  EXPECT_NEAR(lateness(s, t, {0.5, 0.3}, 300), 5.0, 1e-12);
  EXPECT_NEAR(lateness(s, t, {0.5, 0.0}, 100), -5.0, 1e-12);
}

TEST(CatchUp, ALateTroopBackOnItsRouteDrivesFasterUpToItsShareOfVmax) {
  const Scenario s = one_troop(true);
  const TroopSpec& t = s.troops.front();
  // 5 s late with 1.5 m (30 s at cruise) to go: 1.5 m in 25 s.
  EXPECT_NEAR(route_speed(s, t, {0.5, 0}, 300, reaching(), true), 1.5 / 25.0, 1e-12);
  // Very late: no faster than its share of v_max.
  EXPECT_DOUBLE_EQ(route_speed(s, t, {0.5, 0}, 2000, reaching(), true),
                   kCatchUpShare * s.drive.v_max);
  // On time or early: cruise.
  EXPECT_DOUBLE_EQ(route_speed(s, t, {0.5, 0}, 100, reaching(), true), t.cruise_speed);
}

TEST(CatchUp, OnlyBackOnItsRouteWithNoRiskAWayClearAndTheScenarioAllowingIt) {
  const Scenario on = one_troop(true), off = one_troop(false);
  const TroopSpec& t = on.troops.front();
  const Vec2 at(0.5, 0);
  EXPECT_DOUBLE_EQ(route_speed(off, t, at, 300, reaching(), true), t.cruise_speed);
  EXPECT_DOUBLE_EQ(route_speed(on, t, at, 300, reaching(), false), t.cruise_speed);
  LocalInfo risk = reaching();
  risk.risk = true;
  EXPECT_DOUBLE_EQ(route_speed(on, t, at, 300, risk, true), t.cruise_speed);
  for (TroopMode m : {TroopMode::maintenance, TroopMode::bifurcation, TroopMode::unification}) {
    LocalInfo p;
    p.mode = m;
    EXPECT_DOUBLE_EQ(route_speed(on, t, at, 300, p, true), t.cruise_speed);
  }
}

TEST(CatchUp, TheWayIsClearWhenNoTroopIsAheadNearIt) {
  const Scenario s = one_troop(true);
  const TroopSpec& t = s.troops.front();
  GroupInfo g;
  g.hull_radius = 0.15;
  g.centroid = {1.2, 0.5};  // ahead, beside the way
  EXPECT_FALSE(way_clear_to_catch_up({g}, t, {0.5, 0}));
  g.centroid = {1.2, 1.8};  // ahead, far from it
  EXPECT_TRUE(way_clear_to_catch_up({g}, t, {0.5, 0}));
  g.centroid = {-0.2, 0.1};  // behind: passed
  EXPECT_TRUE(way_clear_to_catch_up({g}, t, {0.5, 0}));
  EXPECT_TRUE(way_clear_to_catch_up({}, t, {0.5, 0}));
}

TEST(CatchUp, TheScenarioKeyIsTrueOrFalse) {
  const std::string base =
      "name: c\ntroops:\n  - id: 1\n    robots: [1]\n    start: {x: 0, y: 0}\n"
      "    target: {x: 1, y: 0}\n    cruise_speed: 0.08\n    formation: {shape: line, spacing: "
      "0.12}\n";
  EXPECT_TRUE(parse_scenario(base, "c").catch_up);
  EXPECT_FALSE(parse_scenario(base + "catch_up: false\n", "c").catch_up);
  try {
    parse_scenario(base + "catch_up: sometimes\n", "c");
    ADD_FAILURE() << "catch_up: sometimes was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("expected true or false"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace shoal
