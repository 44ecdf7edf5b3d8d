// The two-leader decision in the geometries of `shoal sweep`'s cells (a
// crossing troop that cannot stop short, a converging one, one ahead that
// cannot get out of the way) and between two troops equal in all but their id.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "decision_harness.h"

namespace shoal {
namespace {

using namespace test;

// ------------------------------------------- geometries of the sweep

/// Two wedge troops as `shoal sweep` builds a cell (its numbers, rounded).
Scenario two_wedges(int n1, const std::string& start1, const std::string& target1, double v1,
                    int n2, const std::string& start2, const std::string& target2, double v2) {
  auto troop = [](int id, int first, int n, const std::string& start, const std::string& target,
                  double v) {
    std::string robots;
    for (int i = 0; i < n; ++i) robots += (i ? ", " : "") + std::to_string(first + i);
    return "  - id: " + std::to_string(id) + "\n    robots: [" + robots + "]\n    start: " + start +
           "\n    target: " + target + "\n    cruise_speed: " + std::to_string(v) +
           "\n    formation: {shape: wedge, spacing: 0.12}\n";
  };
  const std::string yaml = "name: cell\ndt: 0.05\ntime_limit: 90\nstrategy: lorenz\ntroops:\n" +
                           troop(1, 1, n1, start1, target1, v1) +
                           troop(2, 101, n2, start2, target2, v2);
  return parse_scenario(yaml, "cell.yaml");
}

/// Distinct decision epochs a troop's leader took or obeyed over the run.
std::set<std::uint64_t> epochs_of(const Harness& h, TroopId t) {
  std::set<std::uint64_t> out;
  for (const auto& l : h.locals())
    if (l.at(t).risk) out.insert(l.at(t).epoch);
  return out;
}

bool saw_maneuver(const Harness& h, TroopId t, Maneuver m) {
  for (const auto& l : h.locals())
    if (l.at(t).maneuver == m) return true;
  return false;
}

TEST(Decision, CrossingTroopThatCannotStopShortTakesPriority) {
  // Sweep cell 90 deg, ratio 2, 6+6: troop 2 (0.05 m/s, lower f) starts with its
  // front already in troop 1's corridor; troop 1 (0.10 m/s) can still stop.
  const Scenario s =
      two_wedges(6, "{x: -1.02, y: -0.06, heading: 0}", "{x: 1.68, y: -0.06}", 0.10, 6,
                 "{x: 0.06, y: -0.42, heading: 1.5707963267948966}", "{x: 0.06, y: 1.68}", 0.05);
  for (const Tick extra : {Tick{0}, Tick{3}}) {
    SCOPED_TRACE("delay " + std::to_string(extra));
    Harness h(s);
    if (extra > 0)
      h.delay = [extra](TroopId from, TroopId, Tick stamp) -> Tick {
        return (stamp + (from == 1 ? 0 : 2)) % 5 == 0 ? extra : 0;
      };
    h.run();
    ASSERT_TRUE(first_risk(h, 1));
    const LocalInfo& first = h.locals()[*first_risk(h, 1)].at(1);
    EXPECT_GT(first.f_self, first.f_peer) << "troop 1 has the larger f ...";
    check_two_leader_run(h, 2, 1);  // ... and yet troop 2 goes first
    EXPECT_TRUE(saw_maneuver(h, 1, Maneuver::yield));
    expect_everyone_home(h);
  }
}

TEST(Decision, ConvergingSameDirectionYieldsOnceAndTheRiskIsNotRaisedAgain) {
  // Sweep cell 45 deg, ratio 1, 3+4: equal f, troop 1 has priority; troop 2
  // converges on its line from outside its corridor.
  const Scenario s =
      two_wedges(3, "{x: -1.12, y: 0, heading: 0}", "{x: 1.58, y: 0}", 0.10, 4,
                 "{x: -0.7212489168102787, y: -0.8061017305526643, heading: 0.7853981633974483}",
                 "{x: 1.1879393923934001, y: 1.103086578651014}", 0.10);
  Harness h(s);
  h.run();
  check_two_leader_run(h, 1, 2);
  EXPECT_TRUE(saw_maneuver(h, 2, Maneuver::yield));
  EXPECT_FALSE(saw_mode(h, 2, TroopMode::bifurcation));
  // One decision, cleared once P has passed: after it nobody raises the risk again.
  EXPECT_EQ(epochs_of(h, 1).size(), 1u);
  EXPECT_EQ(epochs_of(h, 2).size(), 1u);
  expect_everyone_home(h);
}

TEST(Decision, ATroopReleasedFromYieldingCrossesBehindPAtItsBypassSpeed) {
  // Sweep cell 90 deg, ratio 0.5, 3+4: troop 1 (0.05 m/s) yields to troop 2
  // (0.10 m/s), then crosses its way behind it faster than 0.8 v_max, as far
  // as its followers keep up (method/crossing_speed.h, follower_room.h), and
  // at its cruise speed again beyond it.
  const Scenario s =
      two_wedges(3, "{x: -0.52, y: 0, heading: 0}", "{x: 1.58, y: 0}", 0.05, 4,
                 "{x: 0.06, y: -1.08, heading: 1.5707963267948966}", "{x: 0.06, y: 1.62}", 0.10);
  Harness h(s);
  h.run();
  check_two_leader_run(h, 2, 1);
  EXPECT_TRUE(saw_maneuver(h, 1, Maneuver::yield));
  // Before its yield it cruises; beyond P's corridor (x = 0.06 +- 0.28 m,
  // its followers 0.2 m behind it) it cruises again.
  double fastest = 0, beyond = 0;
  int lagging = 0, outrun = 0;
  for (const auto& g : h.groups()) {
    if (!g.count(1)) continue;
    const GroupInfo& n = g.at(1);
    fastest = std::max(fastest, n.leader_twist.v);
    if (n.leader_pose.x > 0.9 && n.leader_pose.x < 1.2) beyond = std::max(beyond, n.leader_twist.v);
    // How far its followers trail the wedge's slots, 0.12 m behind it along +x.
    double lag = 0;
    for (const auto& q : n.hull)
      if (q.robot != n.leader) lag = std::max(lag, n.leader_pose.x - q.pose.x - 0.12);
    if (n.leader_twist.v > 0.8 * s.drive.v_max + 0.01 && lag > 0.001) {
      ++lagging;
      // Its followers' law would ask v_max + a1 lag of them: it gives up that
      // share (method/follower_room.h).
      const double v = s.drive.v_max;
      if (n.leader_twist.v > v * v / (v + s.sbc.a1 * lag) + 3e-4) ++outrun;
    }
  }
  EXPECT_GT(fastest, 0.8 * s.drive.v_max + 0.01) << "it crosses faster than 0.8 v_max";
  EXPECT_GT(lagging, 10);
  EXPECT_EQ(outrun, 0) << "no faster than its followers keep up";
  EXPECT_NEAR(beyond, 0.05, 0.002) << "and then at its cruise speed";
  expect_everyone_home(h);
}

TEST(Decision, TroopAheadThatCannotGetOutOfTheWayKeepsGoing) {
  // Sweep cell 330 deg, ratio 2, 6+6: troop 2 (0.05 m/s) starts 0.3 m ahead of
  // troop 1 (0.10 m/s), inside its corridor: it cannot clear it before troop 1
  // catches up, so it keeps priority and troop 1 follows, until troop 2 has
  // parked clear of troop 1's way.
  const Scenario s =
      two_wedges(6, "{x: -1.02, y: -0.06, heading: 0}", "{x: 1.68, y: -0.06}", 0.10, 6,
                 "{x: -0.3937306695894643, y: 0.15803847577293395, heading: 5.759586531581287}",
                 "{x: 1.4249226783578564, y: -0.8919615242270671}", 0.05);
  Harness h(s);
  h.run();
  ASSERT_TRUE(first_risk(h, 1));
  const LocalInfo& first = h.locals()[*first_risk(h, 1)].at(1);
  EXPECT_GT(first.f_self, first.f_peer);
  check_two_leader_run(h, 2, 1);
  EXPECT_TRUE(saw_maneuver(h, 1, Maneuver::follow));
  expect_everyone_home(h);
}

// ---------------------------------------------------------------- ties

TEST(Decision, PriorityTieGoesToTheLowerTroopId) {
  const std::vector<std::pair<TroopId, TroopId>> orders = {{1, 2}, {9, 4}};
  for (const auto& [first, second] : orders) {
    SCOPED_TRACE("troops " + std::to_string(first) + " then " + std::to_string(second));
    const Scenario s = twin_troops(first, second);
    const TroopId low = std::min(first, second), high = std::max(first, second);
    Harness h(s);
    h.run();
    const auto r_low = first_risk(h, low), r_high = first_risk(h, high);
    ASSERT_TRUE(r_low && r_high);
    ASSERT_EQ(*r_low, *r_high);
    const LocalInfo& a = h.locals()[*r_low].at(low);
    const LocalInfo& b = h.locals()[*r_low].at(high);
    // The same score on both sides (same speed, distance, size, energy) ...
    EXPECT_EQ(a.f_self, a.f_peer);
    EXPECT_EQ(b.f_self, b.f_peer);
    // ... and the lower troop id has priority, in both leaders' eyes.
    EXPECT_TRUE(a.priority);
    EXPECT_FALSE(b.priority);
    check_two_leader_run(h, low, high);
    EXPECT_TRUE(saw_mode(h, high, TroopMode::bifurcation));
    expect_everyone_home(h);
  }
}

}  // namespace
}  // namespace shoal
