// Unit tests of core/method/troop_plan: P's corridor, the non-priority troop's
// bypass plan (sides, sub-leaders, assignments, f, when to start, clearance at
// the apogee) and the speed laws of a synchronised sub-leader, a yielding troop
// and a following troop (docs/algorithm.md "Lorenz bypass", "Bypass",
// "Other sectors").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "control/drive.h"
#include "control/flocking.h"
#include "geometry/angle.h"
#include "method/bypass_lane.h"
#include "method/lorenz.h"
#include "method/risk.h"
#include "method/troop_plan.h"
#include "scenario/scenario_loader.h"

namespace shoal {
namespace {

Scenario head_on() {
  return load_scenario_file(std::string(SHOAL_SOURCE_DIR) + "/scenarios/paper-head-on.yaml");
}

RobotState robot(RobotId id, double x, double y, double theta, TroopId troop = 1) {
  RobotState st;
  st.id = id;
  st.troop = troop;
  st.pose = {x, y, theta};
  return st;
}

/// The priority troop P: three robots (a wedge opening backwards) around
/// `centre`, heading theta at speed v; centroid and hull radius as the
/// TroopBrain computes them (the triangle's centroid is its vertex mean).
GroupInfo priority_troop_at(Vec2 centre, double theta, double v) {
  GroupInfo g;
  g.troop = 2;
  g.leader = 5;
  const Vec2 h(std::cos(theta), std::sin(theta));
  const Vec2 n(-h.y(), h.x());
  const std::vector<Vec2> pts = {centre + 0.04 * h, centre - 0.08 * h + 0.07 * n,
                                 centre - 0.08 * h - 0.07 * n};
  RobotId id = 5;
  Vec2 sum = Vec2::Zero();
  for (const Vec2& p : pts) {
    g.hull.push_back({id++, {p.x(), p.y(), theta}});
    sum += p;
  }
  g.centroid = sum / 3.0;
  for (const Vec2& p : pts) g.hull_radius = std::max(g.hull_radius, (p - g.centroid).norm());
  g.leader_pose = {pts[0].x(), pts[0].y(), theta};
  g.leader_twist = {v, 0};
  g.cruise_speed = 0.1;
  g.size = 3;
  g.remaining_distance = 2.0;
  g.initial_distance = 2.6;
  return g;
}

/// Assignments by robot id; fails the test when a robot appears twice.
std::map<RobotId, Assignment> by_robot(const BypassCandidate& c) {
  std::map<RobotId, Assignment> out;
  for (const Assignment& a : c.assignments) {
    EXPECT_TRUE(out.emplace(a.robot, a).second) << "robot " << a.robot << " assigned twice";
  }
  return out;
}

const SubLeaderPlan* plan_of(const BypassCandidate& c, RobotId id) {
  for (const SubLeaderPlan& sp : c.subleaders)
    if (sp.robot == id) return &sp;
  return nullptr;
}

/// Every robot exactly once, sorted by id; bypass exactly for the sub-leaders;
/// every flocker behind a sub-leader of its own side.
void expect_consistent(const BypassCandidate& c, const std::vector<RobotState>& troop,
                       const std::map<RobotId, int>& side_of) {
  const auto a = by_robot(c);
  ASSERT_EQ(a.size(), troop.size());
  ASSERT_EQ(c.assignments.size(), troop.size());
  EXPECT_TRUE(
      std::is_sorted(c.assignments.begin(), c.assignments.end(),
                     [](const Assignment& x, const Assignment& y) { return x.robot < y.robot; }));
  for (const RobotState& st : troop) {
    ASSERT_TRUE(a.count(st.id)) << "robot " << st.id << " has no assignment";
    const Assignment& mine = a.at(st.id);
    const SubLeaderPlan* sp = plan_of(c, st.id);
    if (sp) {
      EXPECT_EQ(mine.role, Role::bypass) << "sub-leader " << st.id;
      EXPECT_EQ(sp->side, side_of.at(st.id));
      EXPECT_EQ(sp->origin, st.pose.position());
    } else {
      EXPECT_EQ(mine.role, Role::flock) << "robot " << st.id;
      const SubLeaderPlan* ref = plan_of(c, mine.ref);
      ASSERT_NE(ref, nullptr) << "robot " << st.id << " flocks behind a non-sub-leader";
      EXPECT_EQ(ref->side, side_of.at(st.id)) << "robot " << st.id << " flocks across P's line";
    }
  }
}

std::vector<RobotState> column_at(double x, double y, double theta, double spacing = 0.12) {
  const Vec2 back(-std::cos(theta), -std::sin(theta));
  std::vector<RobotState> out;
  for (RobotId i = 0; i < 4; ++i)
    out.push_back(robot(i + 1, x + i * spacing * back.x(), y + i * spacing * back.y(), theta));
  return out;
}

// ---------------------------------------------------------------- corridor

TEST(TroopPlan, CorridorOfPriorityTroop) {
  const double r = 0.037;
  const GroupInfo p = priority_troop_at({1.0, 0.0}, kPi, 0.1);
  const Corridor c = corridor_of(p, r);
  EXPECT_EQ(c.centre, p.centroid);
  EXPECT_NEAR(c.dir.x(), -1, 1e-12);
  EXPECT_NEAR(c.dir.y(), 0, 1e-12);
  EXPECT_DOUBLE_EQ(c.speed, 0.1);
  EXPECT_NEAR(c.half_width, 0.07 + r, 1e-12);
  // The leader is the front-most body (x = 0.96 heading -x); the rear pair at x = 1.08.
  EXPECT_NEAR(c.front, -0.96 + r, 1e-12);
  EXPECT_NEAR(c.rear, -1.08 - r, 1e-12);
  // Reversing: the corridor runs the way P actually moves.
  GroupInfo back = p;
  back.leader_twist.v = -0.05;
  const Corridor cb = corridor_of(back, r);
  EXPECT_NEAR(cb.dir.x(), 1, 1e-12);
  EXPECT_DOUBLE_EQ(cb.speed, 0.05);
}

// ---------------------------------------------------------------- sides and sub-leaders

TEST(TroopPlan, StraddlingTroopGetsTwoSubLeadersFrontMostOfEachSide) {
  const Scenario s = head_on();
  const TroopSpec& t = *s.troop(1);
  // P comes head-on along y = 0 (its centroid is on the x axis). N heads +x and
  // straddles P's line; robots 3 and 4 sit within and just beyond 1 mm of it.
  const GroupInfo p = priority_troop_at({1.0, 0.0}, kPi, 0.1);
  ASSERT_NEAR(p.centroid.y(), 0, 1e-15);
  const std::vector<RobotState> troop = {
      robot(1, -0.30, 0.12, 0),     // left
      robot(2, -0.26, -0.12, 0),    // right
      robot(3, -0.10, -0.0009, 0),  // left (within 1 mm counts as left), front-most of the left
      robot(4, -0.18, -0.0011, 0),  // right, front-most of the right
  };
  const BypassCandidate c = plan_troop_bypass(s, t, troop, p, kPi, {});
  EXPECT_EQ(c.maneuver, Maneuver::split);
  ASSERT_EQ(c.subleaders.size(), 2u);
  EXPECT_EQ(c.subleaders[0].robot, 3u);
  EXPECT_EQ(c.subleaders[0].side, +1);
  EXPECT_EQ(c.subleaders[1].robot, 4u);
  EXPECT_EQ(c.subleaders[1].side, -1);
  expect_consistent(c, troop, {{1, +1}, {2, -1}, {3, +1}, {4, -1}});
  const auto a = by_robot(c);
  EXPECT_EQ(a.at(1).ref, 3u);
  EXPECT_EQ(a.at(2).ref, 4u);
  // The flockers' frozen (l_d, psi'_d) are where they stand now behind their sub-leader.
  const Slot s1 = flock_slot_now(troop[2].pose, troop[0].pose, 0.0, s.sbc.d);
  EXPECT_DOUBLE_EQ(a.at(1).l_d, s1.l);
  EXPECT_DOUBLE_EQ(a.at(1).psi_d, s1.psi);
  EXPECT_TRUE(c.feasible);
}

TEST(TroopPlan, SubLeaderIsFrontMostAlongForwardNotAlongX) {
  const Scenario s = head_on();
  const TroopSpec& t = *s.troop(1);
  // P heads south-west along the line y = x; N heads north-east, so f = (1, 1)/sqrt 2
  // and n = (-1, 1)/sqrt 2: left is above the line y = x.
  const double th = kPi / 4;
  const GroupInfo p = priority_troop_at({1.0, 1.0}, th + kPi, 0.1);
  // Left (y > x): robot 1 has the largest x, robot 2 the largest x + y.
  // Right (y < x): robot 3 has the largest x, robot 4 the largest x + y.
  const std::vector<RobotState> troop = {
      robot(1, -0.20, -0.05, th),  // x + y = -0.25
      robot(2, -0.25, 0.05, th),   // x + y = -0.20
      robot(3, 0.05, -0.40, th),   // x + y = -0.35
      robot(4, -0.05, -0.20, th),  // x + y = -0.25
  };
  const BypassCandidate c = plan_troop_bypass(s, t, troop, p, kPi, {});
  EXPECT_NEAR(c.forward.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(c.forward.y(), std::sqrt(0.5), 1e-12);
  EXPECT_EQ(c.maneuver, Maneuver::split);
  ASSERT_EQ(c.subleaders.size(), 2u);
  EXPECT_EQ(c.subleaders[0].robot, 2u);
  EXPECT_EQ(c.subleaders[1].robot, 4u);
  expect_consistent(c, troop, {{1, +1}, {2, +1}, {3, -1}, {4, -1}});
}

TEST(TroopPlan, FrontMostTieGoesToTheLowerId) {
  const Scenario s = head_on();
  const TroopSpec& t = *s.troop(1);
  // P comes from behind heading +x, so f = +x exactly (no rounding in cos 0, sin 0).
  const GroupInfo p = priority_troop_at({-1.5, 0.0}, 0.0, 0.1);
  // All on the left; robots 4 and 2 are equally far along f.
  const std::vector<RobotState> troop = {robot(1, -0.40, 0.30, 0), robot(2, -0.20, 0.40, 0),
                                         robot(3, -0.30, 0.50, 0), robot(4, -0.20, 0.20, 0)};
  ASSERT_EQ(Vec2(1, 0), corridor_of(p, s.drive.body_radius).dir);
  const BypassCandidate c = plan_troop_bypass(s, t, troop, p, 0.0, {});
  ASSERT_EQ(c.subleaders.size(), 1u);
  EXPECT_EQ(c.subleaders[0].robot, 2u);
}

TEST(TroopPlan, AllOnOneSideIsOneLobeLedByTheFrontMost) {
  const Scenario s = head_on();
  const TroopSpec& t = *s.troop(1);
  const GroupInfo p = priority_troop_at({1.0, 0.0}, kPi, 0.1);
  for (const double side : {+1.0, -1.0}) {
    SCOPED_TRACE(side > 0 ? "all left" : "all right");
    const std::vector<RobotState> troop = {robot(1, -0.20, side * 0.10, 0),
                                           robot(2, -0.30, side * 0.18, 0),
                                           robot(3, -0.05, side * 0.05, 0),  // front-most
                                           robot(4, -0.32, side * 0.02, 0)};
    const BypassCandidate c = plan_troop_bypass(s, t, troop, p, kPi, {});
    EXPECT_EQ(c.maneuver, Maneuver::one_lobe);
    ASSERT_EQ(c.subleaders.size(), 1u);
    EXPECT_EQ(c.subleaders[0].robot, 3u);
    EXPECT_EQ(c.subleaders[0].side, side > 0 ? +1 : -1);
    const int sd = side > 0 ? +1 : -1;
    expect_consistent(c, troop, {{1, sd}, {2, sd}, {3, sd}, {4, sd}});
    for (const Assignment& a : c.assignments)
      if (a.robot != 3u) {
        EXPECT_EQ(a.ref, 3u);
      }
    EXPECT_TRUE(c.feasible);
  }
}

TEST(TroopPlan, LostRobotsGetNoAssignment) {
  const Scenario s = head_on();
  const TroopSpec& t = *s.troop(1);
  const GroupInfo p = priority_troop_at({1.0, 0.0}, kPi, 0.1);
  std::vector<RobotState> troop = {robot(1, -0.20, 0.10, 0), robot(2, -0.30, -0.10, 0),
                                   robot(3, -0.05, 0.05, 0), robot(4, -0.32, 0.02, 0)};
  troop[1].lost = true;  // the only robot on the right
  const BypassCandidate c = plan_troop_bypass(s, t, troop, p, kPi, {});
  EXPECT_EQ(c.maneuver, Maneuver::one_lobe);
  EXPECT_EQ(c.assignments.size(), 3u);
  EXPECT_EQ(by_robot(c).count(2), 0u);
}

// ---------------------------------------------------------------- forward axis

TEST(TroopPlan, ForwardIsMinusVpHeadOnAndPlusVpSameDirection) {
  const Scenario s = head_on();
  const TroopSpec& t = *s.troop(1);
  const std::vector<RobotState> troop = {robot(1, -0.20, 0.10, 0), robot(2, -0.30, -0.10, 0),
                                         robot(3, -0.05, 0.05, 0), robot(4, -0.32, -0.02, 0)};
  {
    // Head-on: P moves -x, f = -v_P = +x, N's own course.
    const GroupInfo p = priority_troop_at({1.0, 0.0}, kPi, 0.1);
    const BypassCandidate c = plan_troop_bypass(s, t, troop, p, kPi, {});
    const Vec2 vp = corridor_of(p, s.drive.body_radius).dir;
    EXPECT_NEAR((c.forward + vp).norm(), 0, 1e-12);
    EXPECT_DOUBLE_EQ(c.sigma, sigma_of_alpha(kPi));
  }
  {
    // Same direction, P behind N and faster: f = +v_P.
    const GroupInfo p = priority_troop_at({-1.5, 0.0}, 0.0, 0.1);
    const BypassCandidate c = plan_troop_bypass(s, t, troop, p, 0.0, {});
    const Vec2 vp = corridor_of(p, s.drive.body_radius).dir;
    EXPECT_NEAR((c.forward - vp).norm(), 0, 1e-12);
    EXPECT_DOUBLE_EQ(c.sigma, sigma_of_alpha(0.0));
    // Sub-leaders keep at least the troop's cruise speed, as far as the
    // path's ceiling allows (an early one drives on along its lane).
    for (const SubLeaderPlan& sp : c.subleaders) {
      const Bypass b =
          rebuild_bypass(sp.origin, c.forward, sp.side, c.sigma, sp.k, sp.i_start, sp.i_end);
      const double ceiling = lobe_speed_ceiling(b.path(), 0, s.drive);
      EXPECT_GE(sp.speed, std::min(t.cruise_speed, ceiling) - 1e-12);
      EXPECT_LE(sp.speed, ceiling + 1e-12);
    }
  }
  {
    // An oblique P: f is along P's line, signed by N's heading.
    const double th = 5 * kPi / 4;  // P heads south-west, N heads east: v_N . v_P < 0
    const GroupInfo p = priority_troop_at({1.0, 1.0}, th, 0.1);
    const BypassCandidate c = plan_troop_bypass(s, t, troop, p, wrap_2pi(0.0 - th), {});
    EXPECT_NEAR(c.forward.x(), std::cos(kPi / 4), 1e-12);
    EXPECT_NEAR(c.forward.y(), std::sin(kPi / 4), 1e-12);
  }
}

TEST(TroopPlan, ForwardAndYieldFollowTheLiveLeaderNotALostFrontRobot) {
  const Scenario s = head_on();
  const TroopSpec& t = *s.troop(1);
  const double clearance = 2 * s.drive.body_radius + 0.05;
  // Robot 1 was lost in a turn (heading pi/2 + 0.3); robot 2 leads now, heading +x.
  std::vector<RobotState> troop = {robot(1, -0.50, 0.30, kPi / 2 + 0.3), robot(2, -0.20, 0.10, 0),
                                   robot(3, -0.30, -0.10, 0), robot(4, -0.32, 0.02, 0)};
  troop[0].lost = true;
  // Head-on with P heading -x: f must be N's course, +x.
  const BypassCandidate c =
      plan_troop_bypass(s, t, troop, priority_troop_at({1.0, 0.0}, kPi, 0.1), kPi, {});
  EXPECT_GT(c.forward.x(), 0.99) << "f = (" << c.forward.x() << ", " << c.forward.y() << ")";
  // Crossing: the live troop heads south toward P's corridor (y = 0), the lost robot away.
  std::vector<RobotState> crossing = column_at(0.3, 0.8, -kPi / 2);
  crossing[0].lost = true;
  crossing[0].pose.theta = kPi / 2;
  EXPECT_GE(yield_speed_cap(s, t, crossing, priority_troop_at({0.0, 0.0}, 0.0, 0.1), clearance), 0)
      << "the approaching troop gets no speed cap";
}

// ---------------------------------------------------------------- when to split

TEST(TroopPlan, StartNowOnlyWhenPIsClose) {
  const Scenario s = head_on();
  const TroopSpec& t = *s.troop(1);
  const std::vector<RobotState> troop = {robot(1, -0.20, 0.10, 0), robot(2, -0.30, -0.10, 0),
                                         robot(3, -0.05, 0.05, 0), robot(4, -0.32, -0.02, 0)};
  const BypassCandidate far =
      plan_troop_bypass(s, t, troop, priority_troop_at({20.0, 0.0}, kPi, 0.1), kPi, {});
  EXPECT_FALSE(far.start_now);
  EXPECT_GT(far.time_left, far.time_needed + 2.0);
  EXPECT_GT(far.time_needed, 0);
  const BypassCandidate close =
      plan_troop_bypass(s, t, troop, priority_troop_at({0.8, 0.0}, kPi, 0.1), kPi, {});
  EXPECT_TRUE(close.start_now);
  EXPECT_LE(close.time_left, close.time_needed + 2.0);
  // time_left is the gap from P's front to the nearest apogee station, at P's speed.
  EXPECT_NEAR(far.time_left - close.time_left, 19.2 / 0.1, 1e-6);
  // A larger margin starts earlier: the switch is time_left <= time_needed + margin.
  BypassSettings wide;
  wide.margin = far.time_left - far.time_needed + 0.1;
  EXPECT_TRUE(plan_troop_bypass(s, t, troop, priority_troop_at({20.0, 0.0}, kPi, 0.1), kPi, wide)
                  .start_now);
  // P standing still never forces the split...
  GroupInfo standing = priority_troop_at({1.0, 0.0}, kPi, 0.0);
  EXPECT_FALSE(plan_troop_bypass(s, t, troop, standing, kPi, {}).start_now);
  // ...unless it has arrived: it is not coming, so nothing is gained by waiting.
  standing.mode = TroopMode::arrived;
  EXPECT_TRUE(plan_troop_bypass(s, t, troop, standing, kPi, {}).start_now);
}

// ---------------------------------------------------------------- clearance at the apogee

void expect_subgroups_clear(const Scenario& s, const BypassCandidate& c,
                            const std::vector<RobotState>& troop, const GroupInfo& p) {
  const double r = s.drive.body_radius;
  const Corridor cor = corridor_of(p, r);
  const Vec2 n(-c.forward.y(), c.forward.x());
  const double needed = cor.half_width + 2 * r + 0.05;
  const auto a = by_robot(c);
  ASSERT_FALSE(c.subleaders.empty());
  for (const SubLeaderPlan& sp : c.subleaders) {
    // The sub-leader's rebuilt path ends at its apogee.
    const Bypass b =
        rebuild_bypass(sp.origin, c.forward, sp.side, c.sigma, sp.k, sp.i_start, sp.i_end);
    ASSERT_GE(b.points.size(), 2u);
    EXPECT_NEAR((b.points.back() - sp.apogee).norm(), 0, 1e-9);
    EXPECT_LE(b.max_curvature(), 0.8 / s.drive.half_axle + 1e-6);
    for (const RobotState& st : troop) {
      const Assignment& mine = a.at(st.id);
      const bool in_subgroup =
          st.id == sp.robot || (mine.role == Role::flock && mine.ref == sp.robot);
      if (!in_subgroup) continue;
      const Vec2 at_apogee = sp.apogee + (st.pose.position() - sp.origin);
      const double lateral = sp.side * n.dot(at_apogee - cor.centre);
      EXPECT_GE(lateral, needed - 1e-9)
          << "robot " << st.id << " of sub-leader " << sp.robot << " side " << sp.side;
    }
  }
}

TEST(TroopPlan, WholeSubgroupClearsTheCorridorAtTheApogee) {
  const Scenario s = head_on();
  const TroopSpec& t = *s.troop(1);
  {
    SCOPED_TRACE("split, the subgroups' rear robots are nearer P's line than their sub-leaders");
    const GroupInfo p = priority_troop_at({1.0, 0.0}, kPi, 0.1);
    const std::vector<RobotState> troop = {robot(1, -0.12, 0.12, 0), robot(2, -0.24, 0.02, 0),
                                           robot(3, -0.24, -0.0011, 0), robot(4, -0.12, -0.12, 0)};
    const BypassCandidate c = plan_troop_bypass(s, t, troop, p, kPi, {});
    ASSERT_EQ(c.maneuver, Maneuver::split);
    EXPECT_TRUE(c.feasible);
    expect_subgroups_clear(s, c, troop, p);
  }
  {
    SCOPED_TRACE("one lobe of the whole troop, straddling the sub-leader's line");
    const GroupInfo p = priority_troop_at({1.0, -0.05}, kPi, 0.1);
    const std::vector<RobotState> troop = {robot(1, -0.12, 0.0, 0), robot(2, -0.24, 0.12, 0),
                                           robot(3, -0.24, -0.04, 0), robot(4, -0.36, 0.24, 0)};
    const BypassCandidate c = plan_troop_bypass(s, t, troop, p, kPi, {});
    ASSERT_EQ(c.maneuver, Maneuver::one_lobe);
    EXPECT_TRUE(c.feasible);
    expect_subgroups_clear(s, c, troop, p);
  }
  {
    SCOPED_TRACE("oblique meeting, alpha = 5 pi / 4");
    const double th = kPi / 4 + kPi;                                // N heads south-west
    const GroupInfo p = priority_troop_at({-0.2, -0.6}, 0.0, 0.1);  // P heads east
    const Vec2 h(std::cos(th), std::sin(th)), lat(-h.y(), h.x());
    std::vector<RobotState> troop;
    const std::vector<Vec2> wedge = {{0, 0}, {-0.12, 0.1}, {-0.12, -0.1}, {-0.24, 0.2}};
    for (std::size_t i = 0; i < wedge.size(); ++i) {
      const Vec2 q = Vec2(0.1, 0.1) + wedge[i].x() * h + wedge[i].y() * lat;
      troop.push_back(robot(static_cast<RobotId>(i + 1), q.x(), q.y(), th));
    }
    const BypassCandidate c = plan_troop_bypass(s, t, troop, p, 5 * kPi / 4, {});
    EXPECT_TRUE(c.feasible);
    expect_subgroups_clear(s, c, troop, p);
  }
}

// ---------------------------------------------------------------- speed laws

TEST(TroopPlan, SynchronisedSpeedIsArcOverTimeLeftClamped) {
  const Scenario s = head_on();
  Corridor c;
  c.dir = {1, 0};
  c.speed = 0.1;
  c.front = 0.0;
  const Vec2 apogee(1.0, 0.3);  // 1 m ahead of P's front: 10 s left
  const double ceiling = 0.1;
  EXPECT_NEAR(synchronised_speed(0.4, ceiling, c, apogee, 0.02), 0.04, 1e-12);
  // Too little arc: the floor.
  EXPECT_DOUBLE_EQ(synchronised_speed(0.05, ceiling, c, apogee, 0.02), 0.02);
  // Too much arc: the ceiling.
  EXPECT_DOUBLE_EQ(synchronised_speed(2.0, ceiling, c, apogee, 0.02), ceiling);
  // A floor above the ceiling never lifts the speed above the ceiling.
  EXPECT_DOUBLE_EQ(synchronised_speed(0.05, ceiling, c, apogee, 0.5), ceiling);
  // P already at or past the apogee's station, or standing still: full (ceiling) speed.
  Corridor past = c;
  past.front = 1.0;
  EXPECT_DOUBLE_EQ(synchronised_speed(0.4, ceiling, past, apogee, 0.02), ceiling);
  Corridor still = c;
  still.speed = 0;
  EXPECT_DOUBLE_EQ(synchronised_speed(0.4, ceiling, still, apogee, 0.02), ceiling);
}

TEST(TroopPlan, YieldSpeedCapFallsToZeroApproachingTheCorridor) {
  const Scenario s = head_on();
  const TroopSpec& t = *s.troop(1);
  const double r = s.drive.body_radius, clearance = 2 * r + 0.05;
  // P moves east along y = 0; N comes from the north heading south (alpha = 3 pi / 2).
  const GroupInfo p = priority_troop_at({0.0, 0.0}, 0.0, 0.1);
  const Corridor c = corridor_of(p, r);
  const double edge = c.half_width + r + clearance;  // where the nearest robot must stop
  double previous = t.cruise_speed;
  bool saw_cruise = false;
  for (double y = 1.2; y > edge + 1e-4; y -= 0.01) {
    // The troop's nearest robot is its front one, at y.
    const double cap = yield_speed_cap(s, t, column_at(0.3, y, -kPi / 2), p, clearance);
    ASSERT_GE(cap, 0) << "y " << y;
    EXPECT_LE(cap, previous + 1e-12) << "y " << y;
    EXPECT_NEAR(cap, std::min(t.cruise_speed, s.method.final_gain * (y - edge)), 1e-9);
    saw_cruise = saw_cruise || cap == t.cruise_speed;
    previous = cap;
  }
  EXPECT_TRUE(saw_cruise);
  EXPECT_LT(previous, 1e-3);
  EXPECT_LT(yield_speed_cap(s, t, column_at(0.3, edge + 1e-4, -kPi / 2), p, clearance), 1e-4);
  // An oblique approach: the distance to travel is the lateral gap over the closing rate.
  const double th = -kPi / 2 + 0.5;
  const double cap = yield_speed_cap(s, t, column_at(0.3, edge + 0.05, th), p, clearance);
  EXPECT_NEAR(cap, s.method.final_gain * 0.05 / std::abs(std::sin(th)), 1e-9);
  // From the south, heading north, the mirror.
  EXPECT_NEAR(yield_speed_cap(s, t, column_at(0.3, -edge - 0.05, kPi / 2), p, clearance),
              s.method.final_gain * 0.05, 1e-9);
  // Moving away, or along P's line: no cap.
  EXPECT_EQ(yield_speed_cap(s, t, column_at(0.3, 0.6, kPi / 2), p, clearance), -1);
  EXPECT_EQ(yield_speed_cap(s, t, column_at(0.3, 0.6, 0.0), p, clearance), -1);
  EXPECT_EQ(yield_speed_cap(s, t, column_at(0.3, -0.6, -kPi / 2), p, clearance), -1);
}

TEST(TroopPlan, FollowSpeedCapKeepsTheCirclesApart) {
  const Scenario s = head_on();
  const TroopSpec& t = *s.troop(1);  // cruise 0.08
  const RiskParams rp;
  GroupInfo p = priority_troop_at({1.0, 0.0}, 0.0, 0.05);  // P ahead, slower than N
  GroupInfo self = priority_troop_at({0.0, 0.0}, 0.0, 0.08);
  self.troop = 1;
  const double needed = p.hull_radius + self.hull_radius + 2 * rp.r_g;
  auto at_gap = [&](double gap) {
    GroupInfo n = self;
    n.centroid = p.centroid - Vec2(gap, 0);
    return follow_speed_cap(s, t, n, p, rp);
  };
  // Exactly at the gap: P's speed.
  EXPECT_NEAR(at_gap(needed), 0.05, 1e-12);
  // Farther: faster (up to cruise); nearer: slower (down to 0).
  EXPECT_NEAR(at_gap(needed + 0.02), 0.05 + s.method.final_gain * 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(at_gap(needed + 1.0), t.cruise_speed);
  EXPECT_NEAR(at_gap(needed - 0.04), 0.05 - s.method.final_gain * 0.04, 1e-12);
  EXPECT_DOUBLE_EQ(at_gap(needed - 0.5), 0.0);
  // P standing still: half the clearance each as margin instead of R_g.
  p.leader_twist.v = 0;
  const double still = p.hull_radius + self.hull_radius + rp.clearance;
  EXPECT_NEAR(at_gap(still), 0.0, 1e-12);
  EXPECT_NEAR(at_gap(still + 0.1), s.method.final_gain * 0.1, 1e-12);
}

}  // namespace

/// N as three robots (a wedge, as priority_troop_at draws it) at `centre`, heading theta.
GroupInfo non_priority_at(Vec2 centre, double theta, double v) {
  GroupInfo g = priority_troop_at(centre, theta, v);
  g.troop = 1;
  for (auto& h : g.hull) h.robot -= 4;
  g.leader = 1;
  return g;
}

TEST(TroopPlan, CanStopShortOnlyWhileTheWholeHullIsOutsideTheCorridorsEdge) {
  const double r = 0.037, clearance = 2 * r + 0.05;
  // P moves east along y = 0; N comes from the south heading north.
  const GroupInfo p = priority_troop_at({0.0, 0.0}, 0.0, 0.1);
  const Corridor c = corridor_of(p, r);
  const double edge = c.half_width + r + clearance;
  const GroupInfo far = non_priority_at({0.0, -0.8}, kPi / 2, 0.05);
  EXPECT_TRUE(can_stop_short(far, p, r, clearance));
  double front = -1e9;
  for (const auto& h : far.hull) front = std::max(front, h.pose.y);
  const double lead = front + 0.8;  // how far the nearest (front) robot is ahead of `centre`
  EXPECT_TRUE(
      can_stop_short(non_priority_at({0.0, -edge - lead - 0.01}, kPi / 2, 0.05), p, r, clearance));
  EXPECT_FALSE(
      can_stop_short(non_priority_at({0.0, -edge - lead + 0.01}, kPi / 2, 0.05), p, r, clearance));
  // Inside the corridor already, from either side.
  EXPECT_FALSE(can_stop_short(non_priority_at({0.0, -0.1}, kPi / 2, 0.05), p, r, clearance));
  EXPECT_FALSE(can_stop_short(non_priority_at({0.0, 0.1}, -kPi / 2, 0.05), p, r, clearance));
  // Moving away from P's line, or along it: nothing to stop for.
  EXPECT_TRUE(can_stop_short(non_priority_at({0.0, -0.1}, -kPi / 2, 0.05), p, r, clearance));
  EXPECT_TRUE(can_stop_short(non_priority_at({0.5, -0.1}, kPi, 0.05), p, r, clearance));
}

TEST(TroopPlan, ResolutionBySectorAndPlace) {
  const double r = 0.037, clearance = 2 * r + 0.05;
  const GroupInfo p = priority_troop_at({0.0, 0.0}, 0.0, 0.1);
  const auto res = [&](Vec2 at, double theta) {
    const GroupInfo n = non_priority_at(at, theta, 0.08);
    return resolution_of(p, n, meeting_angle(p, n), r, clearance);
  };
  // Crossing: yield, even from inside the corridor (the priority rule keeps
  // such a troop from being N when the other can stop instead).
  EXPECT_EQ(res({1.0, -0.8}, kPi / 2), Resolution::yield);
  EXPECT_EQ(res({1.0, -0.1}, kPi / 2), Resolution::yield);
  // Frontal: bypass.
  EXPECT_EQ(res({1.5, 0.05}, kPi), Resolution::bypass);
  EXPECT_EQ(res({1.5, 0.5}, kPi + 0.6), Resolution::bypass);
  // Same direction, converging from outside the corridor: yield (stop short).
  EXPECT_EQ(res({0.5, -0.9}, kPi / 4), Resolution::yield);
  EXPECT_EQ(res({-0.5, 0.9}, -kPi / 4), Resolution::yield);
  // Same direction inside the corridor, or not closing on P's line: behind P
  // follows, ahead of P bypasses.
  EXPECT_EQ(res({-0.6, 0.02}, 0.1), Resolution::follow);
  EXPECT_EQ(res({-0.6, 0.02}, -0.1), Resolution::follow);
  EXPECT_EQ(res({-0.6, -0.5}, -0.3), Resolution::follow);
  EXPECT_EQ(res({0.6, 0.02}, 0.1), Resolution::bypass);
  // An arrived P is never waited for nor followed: it is gone round.
  GroupInfo arrived = priority_troop_at({0.0, 0.0}, 0.0, 0.0);
  arrived.mode = TroopMode::arrived;
  for (const auto& [at, theta] : {std::pair{Vec2(1.0, -0.8), kPi / 2}, {Vec2(-0.6, 0.02), 0.1}}) {
    const GroupInfo n = non_priority_at(at, theta, 0.08);
    EXPECT_EQ(resolution_of(arrived, n, meeting_angle(arrived, n), r, clearance),
              Resolution::bypass);
  }
}

}  // namespace shoal

namespace shoal {

TEST(TroopPlan, CanClearAheadCountsASplitsHalvesAndALobesWholeHull) {
  const double r = 0.037, clearance = 2 * r + 0.05;
  DriveLimits drive;
  drive.body_radius = r;
  // P moves east along y = 0 at 0.1 m/s; N ahead at 0.05 m/s, same heading.
  const GroupInfo p = priority_troop_at({0.0, 0.0}, 0.0, 0.1);
  // N: two robots side by side, 0.2 m apart across P's line, centred at y.
  const auto clears = [&](double y, double behind_gap) {
    const Corridor c = corridor_of(p, r);
    const double x = c.front + r + behind_gap;
    GroupInfo n = non_priority_at({x, y}, 0.0, 0.05);
    n.hull = {{1, {x, y + 0.1, 0.0}}, {2, {x, y - 0.1, 0.0}}};
    n.leader_pose = n.hull.front().pose;
    n.centroid = {x, y};
    n.hull_radius = 0.1;
    return can_clear_ahead(n, p, 0.0, drive, clearance);
  };
  // Straddling P's line (a split): each robot clears to its own side, 0.1 m
  // nearer the edge than the line. On one side only (one lobe, here 0.11 m
  // right of the line): the robot nearer the line has to cross the rest, 0.01 m
  // short of the edge's distance from the line.
  double split_needed = 0, lobe_needed = 0;
  for (double gap = 0.01; gap < 5.0; gap += 0.01) {
    if (!split_needed && clears(0.0, gap)) split_needed = gap;
    if (!lobe_needed && clears(-0.11, gap)) lobe_needed = gap;
  }
  ASSERT_GT(split_needed, 0);
  ASSERT_GT(lobe_needed, 0);
  // Escape distances need - 0.1 and need - 0.01; the time before contact is
  // proportional to the gap, so the gaps needed are in the same ratio.
  const double need = corridor_of(p, r).half_width + r + clearance;
  EXPECT_NEAR(lobe_needed / split_needed, (need - 0.01) / (need - 0.1), 0.06);
  // Far enough ahead anything clears; touching, nothing does.
  EXPECT_TRUE(clears(-0.11, 5.0));
  EXPECT_FALSE(clears(-0.11, 0.0));
  // Clear of the corridor already.
  EXPECT_TRUE(can_clear_ahead(non_priority_at({0.3, -1.0}, 0.0, 0.05), p, 0.0, drive, clearance));
}

TEST(TroopPlan, ParksAmongAParkedTroopWhoseSpotItsTargetAdjoins) {
  const double clearance = 2 * 0.037 + 0.05;
  GroupInfo p = priority_troop_at({1.5, 0.0}, 0.0, 0.0);
  p.mode = TroopMode::arrived;
  GroupInfo n = non_priority_at({0.0, 0.3}, 0.0, 0.1);
  n.target = {1.55, 0.15};  // beside P's parked formation
  EXPECT_TRUE(parks_among(n, p, clearance));
  EXPECT_TRUE(parking_pair(n, p, clearance));
  EXPECT_TRUE(parking_pair(p, n, clearance));  // the same answer for both leaders
  EXPECT_FALSE(parks_among(p, n, clearance));
  // A target well away from P: N goes around P, if at all.
  n.target = {1.5, 1.0};
  EXPECT_FALSE(parking_pair(n, p, clearance));
  // P still moving: the ordinary method.
  n.target = {1.55, 0.15};
  p.mode = TroopMode::maintenance;
  EXPECT_FALSE(parking_pair(n, p, clearance));
  // Both arrived: nothing to do.
  p.mode = TroopMode::arrived;
  n.mode = TroopMode::arrived;
  EXPECT_FALSE(parking_pair(n, p, clearance));
}

}  // namespace shoal

namespace shoal {

TEST(TroopPlan, TheWayPastAParkedTroopIsJudgedAlongTheWayTheLeaderDrives) {
  const double r = 0.037;
  GroupInfo p = priority_troop_at({1.0, 0.5}, 0.0, 0.0);
  p.mode = TroopMode::arrived;
  // N heads east along y = 0; P parked 0.5 m north of its line.
  GroupInfo n = non_priority_at({0.0, 0.0}, 0.0, 0.08);
  n.target = {2.5, 0.0};
  const Vec2 from = n.leader_pose.position();
  const double keep = 2 * r + 0.04;  // pass_keep
  EXPECT_TRUE(way_past_parked_clear(n, p, r));
  EXPECT_TRUE(way_along_clear_of(n, p, keep, {from, n.target}));
  // On a detour (planned round another troop) that swings north through
  // where P has parked since: blocked, though the straight way is clear.
  EXPECT_FALSE(way_along_clear_of(n, p, keep, {from, {1.0, 0.5}, n.target}));
  // One that swings south, away from P: clear.
  EXPECT_TRUE(way_along_clear_of(n, p, keep, {from, {1.0, -0.5}, n.target}));
  // Straight on past a P parked beside the way: N's northern robot drives
  // along y = 0.07, P's southern one stands at y0 - 0.07. Clear from
  // y0 - 0.14 = keep on, blocked just inside it.
  for (const double y0 : {keep + 0.145, keep + 0.135}) {
    GroupInfo beside = priority_troop_at({1.0, y0}, 0.0, 0.0);
    beside.mode = TroopMode::arrived;
    EXPECT_EQ(way_along_clear_of(n, beside, keep, {from, n.target}), y0 > keep + 0.14) << y0;
  }
}

TEST(TroopPlan, GoingRoundAParkedTroopClearsPastItAndHeadingOn) {
  const double r = 0.037;
  const RiskParams rp{.clearance = 2 * r + 0.05};
  GroupInfo p = priority_troop_at({1.0, 0.0}, 0.0, 0.0);
  p.mode = TroopMode::arrived;
  // N has come round P's north side and is level with it, heading for its
  // target to the east: the way on is clear, but N still turns back towards
  // its line (0.3 rad off): not yet through.
  GroupInfo n = non_priority_at({1.0, 0.35}, 0.3, 0.08);
  n.target = {2.5, 0.35};
  ASSERT_TRUE(path_clear_of(n, p, 2 * r + 0.02));
  EXPECT_FALSE(heads_for_target(n));
  EXPECT_FALSE(decision_cleared(p, n, false, rp, r));
  // Headed along it: through.
  n = non_priority_at({1.0, 0.35}, 0.0, 0.08);
  n.target = {2.5, 0.35};
  EXPECT_TRUE(heads_for_target(n));
  EXPECT_TRUE(decision_cleared(p, n, false, rp, r));
  // Heading on, but P still stands on the way (the circles apart or not).
  n = non_priority_at({0.2, 0.0}, 0.0, 0.08);
  n.target = {2.5, 0.0};
  EXPECT_FALSE(decision_cleared(p, n, false, rp, r));
  // Near its target any heading will do.
  n = non_priority_at({2.4, 0.35}, 1.5, 0.02);
  n.target = {2.5, 0.35};
  EXPECT_TRUE(heads_for_target(n));
}

}  // namespace shoal

namespace shoal {

TEST(TroopPlan, ParkedOutlineKeepsTheHullAndFillsItsEdges) {
  GroupInfo p;
  for (const Vec2& c : {Vec2(0, 0), Vec2(0.3, 0), Vec2(0.3, 0.3), Vec2(0, 0.3)})
    p.hull.push_back({0, {c.x(), c.y(), 0}});
  const std::vector<Vec2> out = parked_outline(p, 0.04);
  // The four corners, and every edge point within half a step of one kept:
  // nothing can slip between two hull robots to the (unlisted) inner ones.
  for (const auto& h : p.hull)
    EXPECT_NE(std::find(out.begin(), out.end(), h.pose.position()), out.end());
  for (int e = 0; e < 4; ++e)
    for (double t = 0; t <= 1.0; t += 0.01) {
      const Vec2 a = p.hull[e].pose.position(), b = p.hull[(e + 1) % 4].pose.position();
      const Vec2 q = a + t * (b - a);
      double nearest = 1e9;
      for (const Vec2& c : out) nearest = std::min(nearest, (c - q).norm());
      EXPECT_LE(nearest, 0.02 + 1e-9) << "edge " << e << " at " << t;
    }
  EXPECT_EQ(out.size(), 4u * 8u);  // each 0.3 m edge in 8 pieces of 0.0375 m
  // Two robots: their one edge, once.
  GroupInfo two;
  two.hull = {p.hull[0], p.hull[1]};
  EXPECT_EQ(parked_outline(two, 0.04).size(), 9u);  // both ends and 7 between
  // A lone robot: itself.
  GroupInfo one;
  one.hull.push_back({0, {1, 2, 0}});
  EXPECT_EQ(parked_outline(one, 0.05), (std::vector<Vec2>{Vec2(1, 2)}));
}

}  // namespace shoal

namespace shoal {

TEST(TroopPlan, AWayCrossesACorridorOnlyAheadOfItsTroopsRear) {
  const double r = 0.037, keep = r + 0.124;
  // P heads east along y = 0 from x = 0.
  const Corridor c = corridor_of(priority_troop_at({0.0, 0.0}, 0.0, 0.1), r);
  // From the north side to the south, ahead of P: across it.
  EXPECT_TRUE(way_crosses_corridor({1.0, 0.6}, {1.0, -0.6}, c, keep));
  // The same well behind P's rear: it has passed there.
  EXPECT_FALSE(way_crosses_corridor({-1.0, 0.6}, {-1.0, -0.6}, c, keep));
  // Along it, outside its width plus keep: clear.
  const double edge = c.half_width + keep;
  EXPECT_FALSE(way_crosses_corridor({0.5, edge + 0.01}, {2.0, edge + 0.01}, c, keep));
  EXPECT_TRUE(way_crosses_corridor({0.5, edge + 0.01}, {2.0, edge - 0.01}, c, keep));
}

}  // namespace shoal
