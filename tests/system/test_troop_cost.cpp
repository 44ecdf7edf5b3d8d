// What the meeting cost each troop, in the report of a real run
// (the launcher's in-process path, which a DDS run shares: run_command).
#include <gtest/gtest.h>

#include <algorithm>

#include "run_support.h"

using shoal::test::shoal_run;
using shoal::test::source_path;
using shoal::test::write_temp_file;

namespace {

TEST(TroopCost, HeadOnThePriorityTroopLosesNothingAndTheOtherPaysForItsBypass) {
  const auto r = shoal_run({source_path("scenarios/paper-head-on.yaml"), "--in-process"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto& s = r.report["summary"];
  ASSERT_FALSE(s["priority_troop"].is_null());
  const long priority = s["priority_troop"].get<long>();
  double largest = 0;
  for (const auto& t : r.report["troops"]) {
    ASSERT_TRUE(t.contains("delay") && t.contains("extra_path") && t.contains("max_turn_back"))
        << t.dump();
    const double delay = t["delay"].get<double>();
    const double turn = t["max_turn_back"].get<double>();
    EXPECT_GE(turn, 0.0);
    EXPECT_LE(turn, 180.0);
    largest = std::max(largest, delay);
    if (t["id"].get<long>() == priority) {
      // It never changes its behaviour: not a tick late, not a step off its way.
      EXPECT_EQ(delay, 0.0);
      EXPECT_EQ(t["extra_path"].get<double>(), 0.0);
      EXPECT_EQ(turn, 0.0);
    } else {
      EXPECT_GT(delay, 0.0);
      EXPECT_GT(t["extra_path"].get<double>(), 0.0);
      EXPECT_GT(turn, 0.0);  // it split: its lobes leave the route's heading
    }
  }
  EXPECT_EQ(s["max_delay"].get<double>(), largest);
  for (const auto& rb : r.report["robots"]) EXPECT_TRUE(rb["extra_path"].is_number()) << rb.dump();
  EXPECT_GE(s["max_turn_back"].get<double>(), 0.0);
  EXPECT_LE(s["max_turn_back"].get<double>(), 180.0);
}

// The paper's head-on meetings: the troop that goes round arrives within a
// second of its solo time even without catching up (--no-catch-up): it
// drives its bypass at up to v_max as its flocks keep up rather than at its
// cruise speed of 0.08 m/s (bypass_speed, flock_room; at 0.8 v_max it was
// 1.55 s and 2.35 s late), on along its lanes past the apogees rather than
// standing there, and reunites at cruise speed. None of its robots turns back
// against its route. Catching up (the default) it arrives sooner still.
TEST(TroopCost, TheHeadOnBypassCostsSecondsNotHalfAMinute) {
  struct Case {
    const char* scenario;
    double max_delay;
  };
  for (const Case& c :
       {Case{"scenarios/paper-head-on.yaml", 1.0}, Case{"scenarios/paper-head-on-6x6.yaml", 1.0}}) {
    const auto off = shoal_run({source_path(c.scenario), "--in-process", "--no-catch-up"});
    const auto on = shoal_run({source_path(c.scenario), "--in-process"});
    ASSERT_EQ(off.exit_code, 0) << c.scenario << off.output;
    ASSERT_EQ(on.exit_code, 0) << c.scenario << on.output;
    for (const auto* r : {&off, &on}) {
      const auto& s = r->report["summary"];
      EXPECT_EQ(s["collisions"].get<long>(), 0) << c.scenario;
      EXPECT_LE(s["max_turn_back"].get<double>(), 100.0) << c.scenario;
      EXPECT_EQ(s["priority_deviation"].get<double>(), 0.0) << c.scenario;
    }
    const double late = off.report["summary"]["max_delay"].get<double>();
    EXPECT_LE(late, c.max_delay) << c.scenario;
    EXPECT_LT(on.report["summary"]["max_delay"].get<double>(), late) << c.scenario;
  }
}

// Two troops meet at right angles at the same speed; troop 1 has priority
// (a tie goes to the lower id) and troop 2 yields. It goes on as soon as
// driving on keeps it clear of troop 1 all the way (method/way_separation),
// not once troop 1's last robot has passed its front: 6.0 s late rather than
// 7.95 s, with catching up off.
TEST(TroopCost, AYieldingTroopGoesOnAsSoonAsTheWaysPart) {
  const std::string path = write_temp_file("crossing.yaml", R"(name: crossing
dt: 0.05
time_limit: 90
strategy: lorenz
troops:
  - id: 1
    robots: [1, 2, 3]
    start: {x: -1.12, y: 0, heading: 0}
    target: {x: 1.58, y: 0}
    cruise_speed: 0.1
    formation: {shape: wedge, spacing: 0.12}
  - id: 2
    robots: [101, 102, 103, 104]
    start: {x: 0.06, y: -1.08, heading: 1.5707963267948966}
    target: {x: 0.06, y: 1.62}
    cruise_speed: 0.1
    formation: {shape: wedge, spacing: 0.12}
)");
  const auto r = shoal_run({path, "--in-process", "--no-catch-up"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto& s = r.report["summary"];
  EXPECT_EQ(s["collisions"].get<long>(), 0);
  EXPECT_EQ(s["priority_troop"].get<long>(), 1);
  EXPECT_EQ(s["priority_deviation"].get<double>(), 0.0);
  EXPECT_GE(s["min_distance_inter_troop"].get<double>(), 2 * 0.037 + 0.02);
  EXPECT_LE(s["max_delay"].get<double>(), 7.0);
  for (const auto& t : r.report["troops"])
    if (t["id"].get<long>() == 2) {
      ASSERT_GE(t["maneuvers"].size(), 2u) << t.dump();
      EXPECT_EQ(t["maneuvers"][1]["maneuver"], "yield");
    }
}

}  // namespace
