// Unit tests of core/method/goal_handover: a goal a wreck blocks is handed a
// lost troop-mate's goal, or moved off the wreck, and the World judges arrival
// at the goal so given.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "method/goal_handover.h"
#include "world/world.h"

namespace shoal {
namespace {

// A wedge of three parked side by side: goals 0.12 m apart, heading +x.
const std::vector<Pose2> kGoals = {{0, 0, 0}, {0.12, 0.12, 0}, {0.12, -0.12, 0}};
constexpr double kKeep = 0.146;
constexpr double kApart = 0.094;
constexpr double kClear = kKeep + 0.01;  // where a moved goal lies from its wreck

std::vector<Pose2> given(const std::vector<bool>& lost, const std::vector<Vec2>& wrecks,
                         const std::vector<Pose2>& goals = kGoals) {
  return goals_given_wrecks(goals, lost, wrecks, kKeep, kApart);
}

TEST(GoalHandover, WithoutAWreckNearAGoalNothingChanges) {
  EXPECT_EQ(given({false, false, false}, {}), kGoals);
  EXPECT_EQ(given({true, false, false}, {{1.5, 0}}), kGoals);
}

TEST(GoalHandover, AMateWhoseGoalAWreckBlocksTakesTheLostOnesGoal) {
  // Robot 0 lost 4 cm from robot 2's goal, far from its own.
  const auto g = given({true, false, false}, {{0.14, -0.09}});
  EXPECT_EQ(g[2], kGoals[0]);
  EXPECT_EQ(g[1], kGoals[1]);
}

TEST(GoalHandover, ATroopsStatesSayWhoIsLost) {
  std::vector<RobotState> troop(3);
  troop[0].lost = true;
  DriveLimits d;
  const auto g = goals_given_wrecks(kGoals, troop, {{0.14, -0.09}}, d);
  EXPECT_EQ(g[2], kGoals[0]);
  EXPECT_DOUBLE_EQ(goal_apart(d), 2 * d.body_radius + 0.02);
}

TEST(GoalHandover, EachLostGoalIsHandedOnceToTheLowerIndexFirst) {
  // Five in a row 0.3 m apart: robot 2 lost 3 cm from robot 3's goal, robot
  // 4 lost 3 cm from robot 1's. Two goals are free and two blocked; the
  // blocked ones, in index order, take the free goal nearest their own.
  const std::vector<Pose2> row = {{0, 0, 0}, {0.3, 0, 0}, {0.6, 0, 0}, {0.9, 0, 0}, {1.2, 0, 0}};
  const auto g = given({false, false, true, false, true}, {{0.88, 0.02}, {0.32, 0.02}}, row);
  EXPECT_EQ(g[1], row[2]);
  EXPECT_EQ(g[3], row[4]);
  EXPECT_EQ(g[0], row[0]);
}

TEST(GoalHandover, AGoalBlockedWithNoGoalToTakeMovesStraightOffTheWreck) {
  // Robot 0 lost between its own goal and robot 1's: both are blocked, and
  // robot 1 has no goal to take. Its goal moves away from the wreck, heading kept.
  const Vec2 wreck(0.06, 0.06);
  const auto g = given({true, false, false}, {wreck});
  const Vec2 away = (kGoals[1].position() - wreck).normalized();
  EXPECT_NEAR((g[1].position() - (wreck + kClear * away)).norm(), 0, 1e-9);
  EXPECT_EQ(g[1].theta, kGoals[1].theta);
  EXPECT_EQ(g[2], kGoals[2]);
}

TEST(GoalHandover, AnotherTroopsWreckMovesTheGoalsItBlocks) {
  // Nobody of this troop lost; another troop's robot stopped 3 cm behind its
  // leader's goal (in a crossing, one troop's start is another's target).
  const Vec2 wreck(0.03, 0);
  const auto g = given({false, false, false}, {wreck});
  EXPECT_NEAR(g[0].x, 0.03 - kClear, 1e-9);
  EXPECT_NEAR(g[0].y, 0, 1e-9);
  // The mates' goals are blocked too (0.15 m off it is more than 0.146 m: not
  // robot 1's): each moves off it on its own side.
  for (std::size_t i = 1; i < 3; ++i) {
    const double was = (kGoals[i].position() - wreck).norm();
    EXPECT_GE((g[i].position() - wreck).norm(), was < kKeep ? kClear - 1e-9 : was);
  }
}

TEST(GoalHandover, AGoalOnTheWreckItselfBacksOffAlongItsHeading) {
  const std::vector<Pose2> one = {{1, 1, std::numbers::pi / 2}};
  const auto g = given({false}, {{1, 1}}, one);
  EXPECT_NEAR(g[0].x, 1, 1e-9);
  EXPECT_NEAR(g[0].y, 1 - kClear, 1e-9);
}

TEST(GoalHandover, AMovedGoalKeepsApartFromTheTroopsOtherGoalsAndEveryWreck) {
  // Straight off the wreck, robot 0's goal would land 2 cm from robot 1's.
  const Vec2 wreck(0, 0);
  const std::vector<Pose2> goals = {{0.05, 0, 0}, {kClear + 0.02, 0, 0}};
  const auto g = given({false, false}, {wreck, {0.3, 0.3}}, goals);
  EXPECT_GE((g[0].position() - goals[1].position()).norm(), kApart);
  EXPECT_GE((g[0].position() - wreck).norm(), kClear - 1e-9);
  EXPECT_LT((g[0].position() - wreck).norm(), kClear + 1e-9);  // on the nearest circle still
  EXPECT_EQ(g[1], goals[1]);
}

TEST(GoalHandover, AGoalWalledInByWrecksStaysAsItIs) {
  // Wrecks every 15 degrees on rings 0.15 m apart out to 0.95 m: no point in
  // reach is clear of them.
  std::vector<Vec2> field;
  for (int a = 0; a < 24; ++a)
    for (double r = 0.05; r < 1.0; r += 0.15)
      field.emplace_back(r * std::cos(a * std::numbers::pi / 12),
                         r * std::sin(a * std::numbers::pi / 12));
  const std::vector<Pose2> one = {{0, 0, 0}};
  EXPECT_EQ(given({false}, field, one), one);
}

TEST(GoalHandover, OneLossPerGoalOrItIsRefused) {
  EXPECT_THROW(given({true}, {{0, 0}}), std::invalid_argument);
}

// The World's side: lost 4 cm from a mate's goal, the mate arrives at the
// lost robot's goal, as its brain was told; another troop's robot whose goal
// the wreck blocks too arrives where its goal moved.
TEST(GoalHandover, TheWorldJudgesArrivalAtTheGoalGiven) {
  WorldConfig c;
  std::vector<RobotSetup> robots = {
      {1, 1, {0.14, -0.09, 0}, {0, 0, 0}},  // stands beside robot 3's goal
      {2, 1, {2, 2, 0}, {0.12, 0.12, 0}},
      {3, 1, {0.01, 0.0, 0}, {0.12, -0.12, 0}},  // on robot 1's goal already, at rest
      {4, 2, {3, 3, 0}, {0.12, -0.12, 0}},       // another troop's, the same point
  };
  World w(c, robots);
  w.mark_lost(0);
  EXPECT_EQ(w.setups()[2].goal.position(), Vec2(0, 0));
  EXPECT_EQ(w.setups()[1].goal.position(), Vec2(0.12, 0.12));
  const Vec2 moved = w.setups()[3].goal.position();  // no troop-mate of robot 1: moved off it
  EXPECT_NEAR((moved - Vec2(0.14, -0.09)).norm(), wreck_keep(c.drive) + 0.01, 1e-9);
  w.step();
  EXPECT_TRUE(w.states()[2].arrived);
  EXPECT_FALSE(w.states()[1].arrived);
}

TEST(GoalHandover, WreckKeepIsTwoBodiesAndAPivotEitherWay) {
  DriveLimits d;
  EXPECT_DOUBLE_EQ(wreck_keep(d), 2 * d.body_radius + 2 * d.half_axle + 0.02);
}

}  // namespace
}  // namespace shoal
