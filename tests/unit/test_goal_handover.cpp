// Unit tests of core/world/goal_handover: a lost robot that stands on a
// troop-mate's goal hands its own goal over, and the World judges arrival
// at the goal handed over.
#include <gtest/gtest.h>

#include "world/goal_handover.h"
#include "world/world.h"

namespace shoal {
namespace {

// A wedge of three parked side by side: goals 0.12 m apart.
const std::vector<Vec2> kGoals = {{0, 0}, {0.12, 0.12}, {0.12, -0.12}};
constexpr double kKeep = 0.146;

TEST(GoalHandover, NobodyLostNobodyHandedOver) {
  const auto h = handed_goals(kGoals, {false, false, false}, {{5, 5}, {6, 6}, {7, 7}}, kKeep);
  EXPECT_EQ(h, (std::vector<std::size_t>{0, 1, 2}));
}

TEST(GoalHandover, AMateWhoseGoalAWreckBlocksTakesTheLostOnesGoal) {
  // Robot 0 lost 4 cm from robot 2's goal, far from its own.
  const auto h = handed_goals(kGoals, {true, false, false}, {{0.14, -0.09}, {1, 1}, {2, 2}}, kKeep);
  EXPECT_EQ(h, (std::vector<std::size_t>{0, 1, 0}));
  // Lost far from every goal: each keeps its own.
  EXPECT_EQ(handed_goals(kGoals, {true, false, false}, {{1.5, 0}, {1, 1}, {2, 2}}, kKeep),
            (std::vector<std::size_t>{0, 1, 2}));
}

TEST(GoalHandover, ATroopsStatesSayWhoIsLostAndWhere) {
  std::vector<RobotState> troop(3);
  const std::vector<Vec2> at = {{0.14, -0.09}, {1, 1}, {2, 2}};
  for (std::size_t i = 0; i < troop.size(); ++i) troop[i].pose = {at[i].x(), at[i].y(), 0};
  troop[0].lost = true;
  EXPECT_EQ(handed_goals(kGoals, troop, kKeep), (std::vector<std::size_t>{0, 1, 0}));
  troop[0].lost = false;
  EXPECT_EQ(handed_goals(kGoals, troop, kKeep), (std::vector<std::size_t>{0, 1, 2}));
}

TEST(GoalHandover, AGoalAWreckBlocksIsHandedToNobody) {
  // Robot 0 lost between its own goal and robot 1's: both are blocked, and
  // robot 1 has no goal to take.
  const auto h = handed_goals(kGoals, {true, false, false}, {{0.06, 0.06}, {1, 1}, {2, 2}}, kKeep);
  EXPECT_EQ(h, (std::vector<std::size_t>{0, 1, 2}));
}

TEST(GoalHandover, EachLostGoalIsHandedOnceToTheLowerIndexFirst) {
  // Five in a row 0.3 m apart: robot 2 lost 3 cm from robot 3's goal, robot
  // 4 lost 3 cm from robot 1's. Two goals are free and two blocked; the
  // blocked ones, in index order, take the free goal nearest their own.
  const std::vector<Vec2> row = {{0, 0}, {0.3, 0}, {0.6, 0}, {0.9, 0}, {1.2, 0}};
  const auto h = handed_goals(row, {false, false, true, false, true},
                              {{9, 9}, {9, 9}, {0.88, 0.02}, {9, 9}, {0.32, 0.02}}, kKeep);
  EXPECT_EQ(h, (std::vector<std::size_t>{0, 2, 2, 4, 4}));
}

TEST(GoalHandover, OneGoalPerRobotOrItIsRefused) {
  EXPECT_THROW(handed_goals(kGoals, {true}, {{0, 0}}, kKeep), std::invalid_argument);
}

// The World's side: lost 4 cm from a mate's goal, the mate arrives at the
// lost robot's goal, as its brain was told.
TEST(GoalHandover, TheWorldJudgesArrivalAtTheGoalHandedOver) {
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
  EXPECT_EQ(w.setups()[3].goal.position(), Vec2(0.12, -0.12));  // no troop-mate of robot 1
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
