// The lane a lobe drives on past its apogee, the lobe's speed ceiling and the
// split's timing (method/bypass_lane.h).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/drive.h"
#include "geometry/angle.h"
#include "method/bypass_lane.h"
#include "method/lorenz.h"

namespace shoal {
namespace {

// The head-on 3 + 4 lobe of test_lorenz: P's line along x, N heading +x.
Bypass head_on_lobe(int side) {
  BypassRequest r;
  r.origin = {0, 0.05 * side};
  r.side = side;
  r.corridor_half_width = 0.15;
  r.subgroup_offsets = {{-0.12, 0.12 * side}};
  return plan_bypass(r);
}

double lateral(const Vec2& p, int side) {
  return side * p.y();
}

TEST(BypassLane, IsAsLongAsAllowedAndEndsShortOfTheTarget) {
  const Vec2 f(1, 0);
  EXPECT_DOUBLE_EQ(lane_length({0, 0.3}, f, {5, 0}), kMaxLane);
  EXPECT_DOUBLE_EQ(lane_length({0, 0.3}, f, {0.8, 0}), 0.8 - kLaneShortOfTarget);
  EXPECT_DOUBLE_EQ(lane_length({0, 0.3}, f, {0.1, 0}), 0.0);  // within the margin
  EXPECT_DOUBLE_EQ(lane_length({0, 0.3}, f, {-2, 0}), 0.0);   // behind
}

TEST(BypassLane, TurnsOntoForwardAndRunsParallelToTheCorridorFartherOut) {
  for (int side : {+1, -1}) {
    const Bypass b = head_on_lobe(side);
    ASSERT_TRUE(b.feasible);
    const Vec2 f(1, 0);
    const Polyline way = bypass_way(b, b.apogee, f, 0.5);
    // It starts as the lobe does, through the apogee.
    EXPECT_EQ(way.points().front(), b.points.front());
    EXPECT_NEAR(way.project(b.apogee), b.length(), 1e-9);
    // It ends heading along f, 0.5 m past the apogee's station.
    EXPECT_NEAR(way.heading(way.length()), 0.0, 1e-9);
    EXPECT_NEAR(f.dot(way.points().back() - b.apogee), 0.5, 1e-9);
    // Past the apogee it never comes nearer P's line than the apogee: the
    // clearance the lobe was solved for holds along the whole lane.
    const double from = way.project(b.apogee);
    for (double s = from; s <= way.length(); s += 0.002)
      EXPECT_GE(lateral(way.point(s), side), lateral(b.apogee, side) - 1e-9) << s;
    // The turn is followable: no tighter than its radius.
    for (double s = from + 0.002; s < way.length() - 0.002; s += 0.002)
      EXPECT_LE(std::abs(way.curvature(s)), 1.0 / kLaneTurnRadius * 1.01) << s;
  }
}

TEST(BypassLane, NoLaneIsTheLobeAlone) {
  const Bypass b = head_on_lobe(+1);
  const Polyline way = bypass_way(b, b.apogee, {1, 0}, 0.0);
  EXPECT_EQ(way.points(), b.points);
}

TEST(BypassLane, SpeedIsCruiseUnlessPComesUpFromBehind) {
  const Vec2 f(1, 0);
  EXPECT_DOUBLE_EQ(lane_speed(0.08, {-0.1, 0}, f), 0.08);  // head-on: any speed lets P pass
  EXPECT_DOUBLE_EQ(lane_speed(0.08, {0, 0.1}, f), 0.08);   // across: nothing along the lane
  // P comes up behind at 0.1 m/s: the lane is driven at half that, so P passes.
  EXPECT_DOUBLE_EQ(lane_speed(0.08, {0.1, 0}, f), kLanePassShare * 0.1);
  EXPECT_DOUBLE_EQ(lane_speed(0.03, {0.1, 0}, f), 0.03);
}

TEST(BypassSpeed, IsVmaxUnlessPComesUpFromBehind) {
  const DriveLimits d;
  const Vec2 f(1, 0);
  // Head-on or across, the plan asks v_max of any troop (the curvature ahead
  // and the flock's room slow the sub-leader: lobe_speed_ceiling, flock_room).
  EXPECT_DOUBLE_EQ(bypass_speed(0.05, {-0.1, 0}, f, d), d.v_max);
  EXPECT_DOUBLE_EQ(bypass_speed(0.05, {0, 0.1}, f, d), d.v_max);
  EXPECT_DOUBLE_EQ(bypass_speed(0.12, {-0.1, 0}, f, d), d.v_max);
  // P comes up from behind: the troop must let it pass, and keeps its cruise.
  EXPECT_DOUBLE_EQ(bypass_speed(0.05, {0.1, 0}, f, d), 0.05);
}

TEST(LobeSpeed, IsBoundedByTheCurvatureAheadNotTheLobesTightest) {
  const DriveLimits d;
  const Bypass b = head_on_lobe(+1);
  const Polyline path = b.path();
  // On a straight way: what the wheels give, v_max.
  EXPECT_DOUBLE_EQ(lobe_speed_ceiling(Polyline::straight({0, 0}, {1, 0}), 0.2, d), d.v_max);
  // Mid-lobe the ceiling is well above the old 0.8 V_m(kappa_max of the whole lobe).
  const double old = 0.8 * speed_ceiling(b.max_curvature(), d);
  EXPECT_GT(lobe_speed_ceiling(path, 0.5 * path.length() - kLobeCurveLookahead, d), old + 0.01);
  // Nowhere above what the curvature just ahead allows the robot's own wheels.
  for (double s = 0; s < path.length(); s += 0.01)
    EXPECT_LE(lobe_speed_ceiling(path, s, d),
              speed_ceiling(std::abs(path.curvature(s)), d) + 1e-12);
}

TEST(LobeSpeed, TheSplitIsTimedByTheDriveTimeNotTheSlowestSpeedEverywhere) {
  const DriveLimits d;
  const Bypass b = head_on_lobe(+1);
  const Polyline path = b.path();
  const double cruise = 0.08;
  const double t = lobe_drive_time(path, cruise, d);
  EXPECT_GE(t, path.length() / cruise - 1e-9);  // never faster than cruise
  // Timed at the speed the flock always keeps up with, not the ceiling.
  EXPECT_GE(lobe_drive_time(path, d.v_max, d), path.length() / (kLobeSpeedShare * d.v_max) - 1e-9);
  // Faster than the whole lobe at its tightest curvature's speed (the old timing).
  const double slowest = std::min(cruise, 0.8 * speed_ceiling(b.max_curvature(), d));
  EXPECT_LT(t, path.length() / slowest - 1.0);
}

}  // namespace
}  // namespace shoal
