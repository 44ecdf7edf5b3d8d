// Unit tests of how a troop ends at its target (core/method/troop_brain): a
// leader inside the arrival radius with its goal off its nose stops rather than
// circle it, and the followers of an arrived leader end on their own goals
// however that leader stands.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "geometry/angle.h"
#include "method/troop_brain.h"
#include "scenario/scenario.h"
#include "scenario/scenario_loader.h"

namespace shoal {
namespace {

/// One wedge troop of three, 2 m east, alone.
Scenario one_troop() {
  return parse_scenario(
      "name: arrival\ndt: 0.05\ntime_limit: 60\nstrategy: lorenz\ntroops:\n"
      "  - id: 1\n    robots: [1, 2, 3]\n    start: {x: 0.0, y: 0.0}\n"
      "    target: {x: 2.0, y: 0.0}\n    cruise_speed: 0.08\n"
      "    formation: {shape: wedge, spacing: 0.12}\n",
      "arrival.yaml");
}

/// Every robot of the troop on its goal, at rest, rays clear.
std::vector<RobotState> at_goals(const Scenario& s) {
  const TroopSpec& t = s.troops.front();
  std::vector<RobotState> out;
  for (std::size_t i = 0; i < t.robots.size(); ++i) {
    RobotState st;
    st.id = t.robots[i];
    st.troop = t.id;
    st.pose = goal_pose(s, t, i);
    st.rays.fill(s.avoidance.ray_range);
    out.push_back(st);
  }
  return out;
}

Twist twist_of(const WheelCommand& c, const Scenario& s) {
  return {(c.wheels.left + c.wheels.right) / 2,
          (c.wheels.right - c.wheels.left) / (2 * s.drive.half_axle)};
}

/// The command robot `id` gives at tick 0 with its troop standing as `troop`
/// (a follower is handed its leader's LocalInfo of that tick).
Twist command_of(const Scenario& s, RobotId id, const std::vector<RobotState>& troop) {
  TroopBrain leader(s, troop.front().id);
  Observation obs;
  obs.tick = 0;
  obs.troop = troop;
  const Decision ld = leader.step(obs);
  if (id == troop.front().id) return twist_of(ld.command, s);
  TroopBrain follower(s, id);
  obs.local_prev = ld.local;
  return twist_of(follower.step(obs).command, s);
}

TEST(Arrival, ALeaderInsideTheArrivalRadiusStopsWhenItsGoalIsOffItsNose) {
  const Scenario s = one_troop();
  ASSERT_GT(s.method.arrive_radius, 0.02);
  auto troop = at_goals(s);
  const Pose2 goal = troop[0].pose;
  // 0.02 m short of the goal on its line, facing it: it drives the last bit.
  troop[0].pose = {goal.x - 0.02, goal.y, 0.0};
  EXPECT_GT(command_of(s, 1, troop).v, 0);
  // As far from it, but beside it and facing away along the route: reaching it
  // would take a loop on the tightest arc, and another, and another. It stops
  // (and has arrived: it is within the arrival radius).
  troop[0].pose = {goal.x, goal.y - 0.02, 0.0};
  const Twist u = command_of(s, 1, troop);
  EXPECT_EQ(u.v, 0);
  EXPECT_EQ(u.w, 0);
}

TEST(Arrival, AFollowerOfAnArrivedLeaderEndsOnItsOwnGoal) {
  const Scenario s = one_troop();
  auto troop = at_goals(s);
  // The leader has arrived turned by a right angle (it stopped rather than circle).
  troop[0].arrived = true;
  troop[0].pose.theta = wrap_pi(troop[0].pose.theta + kPi / 2);
  // Follower 2 faces back along the route, its axle 2 d past its goal: its
  // control point is then exactly on its slot of the leader's goal pose, and
  // the formation law alone would leave it standing 0.06 m off its goal.
  const Pose2 g = troop[1].pose;
  const Vec2 ahead(std::cos(g.theta), std::sin(g.theta));
  const Vec2 at = g.position() + 2 * s.sbc.d * ahead;
  troop[1].pose = {at.x(), at.y(), wrap_pi(g.theta + kPi)};
  ASSERT_GT((at - g.position()).norm(), s.method.arrive_radius);
  const Twist u = command_of(s, 2, troop);
  // It drives straight at its goal (dead ahead).
  EXPECT_GT(u.v, 0.01);
  EXPECT_NEAR(u.w, 0, 1e-9);
  // On its goal, it stays.
  troop[1].pose = g;
  EXPECT_EQ(command_of(s, 2, troop).v, 0);
}

}  // namespace
}  // namespace shoal
