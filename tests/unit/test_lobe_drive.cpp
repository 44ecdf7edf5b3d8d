// A sub-leader drives its lobe faster than kLobeSpeedShare v_max only as far
// as the robots that flock behind it keep up (method/follower_room.h, in
// TroopMotion::drive_bypass): the whole TroopMotion of a sub-leader on a
// lobe planned by plan_troop_bypass, not the room function alone.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/angle.h"
#include "method/bypass_lane.h"
#include "method/lorenz.h"
#include "method/motion.h"
#include "method/troop_brain.h"
#include "method/troop_plan.h"
#include "troop_plan_samples.h"

namespace shoal {
namespace {

using test::head_on;
using test::priority_troop_at;
using test::robot;

// Troop 1 of the head-on scenario split round P coming along y = 0 (as
// TroopPlan.StraddlingTroopGetsTwoSubLeadersFrontMostOfEachSide): robot 3
// leads the left lobe and robot 1 flocks behind it. The sub-leader stands
// where its lobe bends least, on its path and along it, well into the lobe
// (a plan some ticks after the split), and its flocker `lag` m behind its
// place.
struct LobeMidway {
  Scenario s = head_on();
  LocalInfo plan;
  std::vector<RobotState> troop;
  double top = 0;  ///< the curvature's ceiling where the sub-leader stands
};

LobeMidway lobe_midway(double lag) {
  LobeMidway m;
  const TroopSpec& t = *m.s.troop(1);
  const GroupInfo p = priority_troop_at({1.0, 0.0}, kPi, 0.1);
  m.troop = {robot(1, -0.30, 0.12, 0), robot(2, -0.26, -0.12, 0), robot(3, -0.10, -0.0009, 0),
             robot(4, -0.18, -0.0011, 0)};
  const BypassCandidate c = plan_troop_bypass(m.s, t, m.troop, p, kPi, {});
  m.plan.troop = 1;
  m.plan.mode = TroopMode::bifurcation;
  m.plan.maneuver = c.maneuver;
  m.plan.forward = c.forward;
  m.plan.sigma = c.sigma;
  m.plan.subleaders = c.subleaders;
  m.plan.assignments = c.assignments;
  m.plan.split_tick = 10;
  m.plan.tick = 60;
  for (SubLeaderPlan& sp : m.plan.subleaders) sp.speed = m.s.drive.v_max;
  const SubLeaderPlan& sp = m.plan.subleaders.front();
  EXPECT_EQ(sp.robot, 3u);
  const Bypass b =
      rebuild_bypass(sp.origin, c.forward, sp.side, c.sigma, sp.k, sp.i_start, sp.i_end);
  const Polyline path(b.points);
  // Where the ceiling is highest, in the lobe's first half (far from its end).
  double at = 0;
  for (double s = 0; s < 0.5 * path.length(); s += 0.005) {
    const double v = lobe_speed_ceiling(path, s, m.s.drive);
    if (v > m.top) {
      m.top = v;
      at = s;
    }
  }
  const Vec2 q = path.point(at);
  const double heading = path.heading(at);
  RobotState& lead = m.troop[2];
  lead.pose = {q.x(), q.y(), heading};
  lead.applied = {m.top, m.top * path.curvature(at)};
  // The flocker's control point on its place (the bearing frozen in the world
  // frame), then `lag` m back along the sub-leader's heading.
  const double theta_f = std::atan2(c.forward.y(), c.forward.x());
  for (const Assignment& a : c.assignments) {
    if (a.robot != 1) continue;
    EXPECT_EQ(a.role, Role::flock);
    EXPECT_EQ(a.ref, 3u);
    const Vec2 place = q + a.l_d * Vec2(std::cos(theta_f + a.psi_d), std::sin(theta_f + a.psi_d));
    const Vec2 back = -lag * Vec2(std::cos(heading), std::sin(heading));
    const Vec2 at_place = place + back - m.s.sbc.d * Vec2(std::cos(heading), std::sin(heading));
    m.troop[0].pose = {at_place.x(), at_place.y(), heading};
    m.troop[0].applied = lead.applied;
  }
  return m;
}

double subleader_speed(const LobeMidway& m) {
  TroopMotion motion(m.s, *m.s.troop(1), 2);
  Observation obs;
  obs.tick = m.plan.tick;
  obs.troop = m.troop;
  return motion.execute(obs, 0, m.plan).v;
}

TEST(LobeDrive, FasterThanTheSureShareWhileItsFlockKeepsUp) {
  const LobeMidway m = lobe_midway(0);
  ASSERT_GT(m.top, kLobeSpeedShare * m.s.drive.v_max + 0.01);
  EXPECT_NEAR(subleader_speed(m), m.top, 2e-3);
}

TEST(LobeDrive, SlowerAsFarAsALaggingFlockerLacksRoom) {
  const LobeMidway on_place = lobe_midway(0);
  const LobeMidway lagging = lobe_midway(0.01);
  const double v = subleader_speed(lagging);
  // Its law would ask about top + a1 lag of the flocker, beyond its wheels:
  // the sub-leader gives up that share, and never drops below the sure speed.
  const double top = lagging.top;
  EXPECT_LT(v, subleader_speed(on_place) - 0.005);
  EXPECT_NEAR(v, top * top / (top + lagging.s.sbc.a1 * 0.01), 2e-3);
  EXPECT_GE(v, kLobeSpeedShare * lagging.s.drive.v_max - 1e-9);
}

}  // namespace
}  // namespace shoal
