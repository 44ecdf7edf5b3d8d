// Unit tests of core/geometry/clear_path: a robot's own path among robots
// that stand still (the final approach among a parked troop).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/clear_path.h"

namespace shoal {
namespace {

TEST(ClearPath, NothingInTheWayGivesTheStraightLine) {
  const auto path = plan_clear_path({0, 0}, {1, 0.5}, {});
  ASSERT_TRUE(path);
  EXPECT_NEAR(path->length(), std::hypot(1.0, 0.5), 1e-9);
  EXPECT_EQ(path->points().front(), Vec2(0, 0));
  EXPECT_EQ(path->points().back(), Vec2(1, 0.5));
}

TEST(ClearPath, StartAndGoalOffTheGridAreFine) {
  // Neither lies on a cell centre of the grid the planner lays out.
  const auto path = plan_clear_path({0.717, -0.13}, {1.5223734, -0.3458022}, {{1.44, -0.30}});
  ASSERT_TRUE(path);
  EXPECT_GE(path_clearance(*path, {{1.44, -0.30}}), ClearPathParams{}.hard);
}

TEST(ClearPath, GoesAroundARobotOnTheLineAndKeepsTheHardDistance) {
  const std::vector<Vec2> standing{{0.5, 0.0}};
  ClearPathParams p;
  const auto path = plan_clear_path({0, 0}, {1, 0}, standing, p);
  ASSERT_TRUE(path);
  EXPECT_GE(path_clearance(*path, standing), p.hard - 1e-9);
  // It prefers the soft distance when there is room for it.
  EXPECT_GE(path_clearance(*path, standing), p.soft - 0.01);
  EXPECT_LT(path->length(), 1.3);  // a detour, not a wander
}

TEST(ClearPath, ThreadsTheMiddleOfAGapWiderThanTwiceTheHardDistance) {
  // Two robots 0.18 m apart across the line: the gap's middle is 0.09 m from
  // each, more than the hard 0.08 m, less than the soft 0.13 m.
  const std::vector<Vec2> standing{{0.5, 0.09}, {0.5, -0.09}};
  ClearPathParams p;
  p.margin = 0.05;  // no room to go around the pair: through the gap it is
  const auto path = plan_clear_path({0, 0}, {1, 0}, standing, p);
  ASSERT_TRUE(path);
  EXPECT_GE(path_clearance(*path, standing), p.hard);
  EXPECT_NEAR(path->point(path->project({0.5, 0})).y(), 0.0, 0.006);
}

TEST(ClearPath, NoPathThroughAGapNarrowerThanTwiceTheHardDistance) {
  // A ring of robots 0.12 m apart around the goal: gaps of 0.06 m from each
  // neighbour's centre, below the hard 0.08 m: the goal is enclosed.
  std::vector<Vec2> ring;
  const double radius = 0.12 / (2 * std::sin(3.14159265358979 / 12));
  for (int k = 0; k < 12; ++k)
    ring.emplace_back(radius * std::cos(k * 3.14159265358979 / 6),
                      radius * std::sin(k * 3.14159265358979 / 6));
  EXPECT_FALSE(plan_clear_path({1, 0}, {0, 0}, ring));
}

TEST(ClearPath, MayLeaveATightStartButNeverGoesDeeper) {
  // The start is already 0.06 m from a standing robot (closer than hard).
  const std::vector<Vec2> standing{{0.06, 0.0}};
  ClearPathParams p;
  const auto path = plan_clear_path({0, 0}, {-0.5, 0.3}, standing, p);
  ASSERT_TRUE(path);
  EXPECT_GE(path_clearance(*path, standing), 0.06 - p.cell - 1e-9);
}

TEST(ClearPath, TheGoalItselfMayBeTight) {
  // A goal 0.076 m from a standing robot (a parked neighbour) is reachable.
  const std::vector<Vec2> standing{{1.076, 0.0}};
  const auto path = plan_clear_path({0, 0}, {1, 0}, standing);
  ASSERT_TRUE(path);
  EXPECT_EQ(path->points().back(), Vec2(1, 0));
}

TEST(ClearPath, ADegenerateRequestGivesNoPath) {
  EXPECT_FALSE(plan_clear_path({0.3, 0.3}, {0.3, 0.3}, {}));
}

}  // namespace
}  // namespace shoal
