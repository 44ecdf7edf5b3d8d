// The non-priority troop's bypass plan (core/method/troop_plan): P's corridor,
// sides and sub-leaders, the forward axis, when to split, and every subgroup
// clear of the corridor at its apogee (docs/method.md "Lorenz bypass",
// "Bypass").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "control/drive.h"
#include "control/flocking.h"
#include "epuck.h"
#include "geometry/angle.h"
#include "method/bypass_lane.h"
#include "method/lorenz.h"
#include "method/risk.h"
#include "method/troop_plan.h"
#include "troop_plan_samples.h"

namespace shoal {
namespace {

using namespace test;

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

// ---------------------------------------------------------------- corridor

TEST(TroopPlan, CorridorOfPriorityTroop) {
  const double r = kBodyRadius;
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

}  // namespace
}  // namespace shoal
