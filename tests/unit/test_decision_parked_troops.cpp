// Troops going round a troop that has parked on their way: in formation and
// without a split, a reuniting robot driving at the corner its leader gives it
// or holding when told to, and four crossing troops all ending home.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "control/drive.h"
#include "decision_harness.h"

namespace shoal {
namespace {

using namespace test;

// Troop 1 heads east through the spot where troop 2 has already parked;
// troop 3, far to the north, makes it a run of more than two troops.
Scenario parked_on_the_way() {
  return parse_scenario(
      "name: parked-on-the-way\ndt: 0.05\ntime_limit: 90\nstrategy: lorenz\ntroops:\n"
      "  - id: 1\n    robots: [1, 2, 3]\n    start: {x: -1.5, y: 0.0}\n"
      "    target: {x: 2.2, y: 0.0}\n    cruise_speed: 0.08\n"
      "    formation: {shape: wedge, spacing: 0.12}\n"
      "  - id: 2\n    robots: [4, 5, 6]\n    start: {x: 0.95, y: 0.0}\n"
      "    target: {x: 1.1, y: 0.0}\n    cruise_speed: 0.08\n"
      "    formation: {shape: wedge, spacing: 0.12}\n"
      "  - id: 3\n    robots: [7, 8, 9]\n    start: {x: -1.5, y: 3.0}\n"
      "    target: {x: 2.2, y: 3.0}\n    cruise_speed: 0.08\n"
      "    formation: {shape: wedge, spacing: 0.12}\n",
      "parked-on-the-way.yaml");
}

TEST(Decision, ATroopGoesRoundAParkedOneInFormationAndEndsOnItsGoals) {
  const Scenario s = parked_on_the_way();
  Harness h(s);
  h.run();
  const World& w = h.world();
  for (const RobotState& st : w.states()) EXPECT_TRUE(st.arrived) << "robot " << st.id;
  // Troop 1 never splits: a parked troop is gone round on a planned path, not
  // with a Lorenz lobe timed on its (nil) speed.
  std::size_t split = 0;
  double aside = 0;  // how far troop 1's leader left the straight line y = 0
  for (const auto& locals : h.locals()) {
    if (!locals.count(1)) continue;
    const LocalInfo& l = locals.at(1);
    split += l.mode == TroopMode::bifurcation;
    aside = std::max(aside, std::abs(l.leader_pose.y));
  }
  EXPECT_GT(aside, 0.15) << "troop 1 never went round the parked troop";
  EXPECT_EQ(split, 0u) << "ticks troop 1 spent split";
  EXPECT_EQ(w.metrics().collisions, 0u);
  // Round it with room: the detour keeps troop 1's formation radius and a body
  // from each parked robot (the closest pass is a follower's).
  EXPECT_GT(w.metrics().min_distance_inter, 2 * s.drive.body_radius + 0.02);
}

/// Robot `self`'s command at tick 1 when troop 1 (of parked_on_the_way) is
/// reuniting with `plan` as its roles, its leader (robot 1) standing `ahead`
/// metres east of its start.
Twist reuniting_command(const Scenario& s, RobotId self, const std::vector<Assignment>& plan,
                        double ahead = 0) {
  const World w = World::from_scenario(s);
  TroopBrain b(s, self);
  Observation obs;
  for (RobotId r : b.troop_robots()) obs.troop.push_back(w.states()[w.index_of(r)]);
  b.step(obs);  // tick 0: the plan it acts on comes from tick 1 on
  obs.tick = 1;
  for (RobotState& st : obs.troop) st.tick = 1;
  obs.troop[0].pose.x += ahead;
  LocalInfo l;
  l.troop = 1;
  l.leader = 1;
  l.leader_pose = obs.troop[0].pose;
  l.mode = TroopMode::unification;
  l.assignments = plan;
  obs.local_prev = l;
  return from_wheels(b.step(obs).command.wheels, s.drive.half_axle);
}

Assignment role_of(RobotId robot, Role role) {
  Assignment a;
  a.robot = robot;
  a.role = role;
  return a;
}

TEST(Decision, AReunitingRobotGivenACornerDrivesAtItNotAtItsSlot) {
  const Scenario s = parked_on_the_way();
  // Robot 2, a follower of troop 1, reuniting (set leader of its own set); the
  // leader's plan gives it a corner to its left, round a parked troop.
  const auto command_for = [&](std::optional<Vec2> via) {
    std::vector<Assignment> plan = {role_of(1, Role::route), role_of(2, Role::set_lead),
                                    role_of(3, Role::slot)};
    plan[1].via = via;
    return reuniting_command(s, 2, plan);
  };
  const World w = World::from_scenario(s);
  const Pose2 me = w.states()[w.index_of(2)].pose;
  const Vec2 left = me.position() + 0.3 * Vec2(-std::sin(me.theta), std::cos(me.theta));
  const Vec2 right = me.position() - 0.3 * Vec2(-std::sin(me.theta), std::cos(me.theta));
  const Twist to_left = command_for(left), to_right = command_for(right);
  EXPECT_GT(to_left.w, 0.5) << "does not turn for a corner on its left";
  EXPECT_LT(to_right.w, -0.5) << "does not turn for a corner on its right";
  // Without a corner it keeps to its slot, as before (it stands in it: no turn).
  EXPECT_LT(std::abs(command_for(std::nullopt).w), 0.1);
}

TEST(Decision, AReunitingRobotToldToHoldStops) {
  const Scenario s = parked_on_the_way();
  // Robot 2 reuniting, 0.3 m from a slot that its leader's plan says lies
  // across a moving troop's corridor: it waits; without the hold it drives on.
  const auto command_for = [&](bool hold) {
    std::vector<Assignment> plan = {role_of(1, Role::route), role_of(2, Role::slot),
                                    role_of(3, Role::slot)};
    plan[1].hold = hold;
    return reuniting_command(s, 2, plan, 0.3);  // the leader (and so the slot) 0.3 m on
  };
  const Twist held = command_for(true), free = command_for(false);
  EXPECT_EQ(held.v, 0.0);
  EXPECT_EQ(held.w, 0.0);
  EXPECT_GT(free.v, 0.01) << "the robot does not move for its slot without the hold";
}

TEST(Decision, FourTroopsOneParkingBesideAnothersWayAllEndHome) {
  // Four troops whose ways cross, troop 2 parking on its goal beside troop
  // 4's way (a start beside another troop's target, as the generator no
  // longer draws): every robot ends home, with no contact.
  const Scenario s = parse_scenario(
      "name: many-n4-s10\ndt: 0.05\ntime_limit: 240\nseed: 10\nstrategy: lorenz\n"
      "coordinator: off\ntroops:\n"
      "  - id: 1\n"
      "    robots: [101, 102, 103]\n"
      "    start: {x: 0.38821995197947889, y: 1.5857361839764466}\n"
      "    target: {x: -0.66814161308250375, y: -1.4568972541043768}\n"
      "    cruise_speed: 0.071082210131410278\n"
      "    formation: {shape: wedge, spacing: 0.12}\n"
      "  - id: 2\n"
      "    robots: [201, 202, 203]\n"
      "    start: {x: -0.34477664083754322, y: -1.0533115321219471}\n"
      "    target: {x: 0.16223550096193201, y: 0.65864374147333926}\n"
      "    cruise_speed: 0.091732875189862922\n"
      "    formation: {shape: wedge, spacing: 0.12}\n"
      "  - id: 3\n"
      "    robots: [301, 302, 303]\n"
      "    start: {x: -1.2553540029778656, y: 0.76998688776529778}\n"
      "    target: {x: 1.8096015477314049, y: -0.88611753755750511}\n"
      "    cruise_speed: 0.085371039441806504\n"
      "    formation: {shape: wedge, spacing: 0.12}\n"
      "  - id: 4\n"
      "    robots: [401, 402, 403]\n"
      "    start: {x: -0.53108582775433488, y: 1.5814672789115203}\n"
      "    target: {x: 1.0745592830243171, y: -1.6962881060612853}\n"
      "    cruise_speed: 0.095134300103551631\n"
      "    formation: {shape: wedge, spacing: 0.12}\n",
      "many-n4-s10.yaml");
  Harness h(s);
  h.run();
  for (const RobotState& st : h.world().states()) EXPECT_TRUE(st.arrived) << "robot " << st.id;
  EXPECT_EQ(h.world().metrics().collisions, 0u);
  EXPECT_GE(h.world().metrics().min_distance_inter, 2 * s.drive.body_radius + 0.02);
}

}  // namespace
}  // namespace shoal
