// Unit tests of core/method/unification: proximity sets by union-find over
// overlapping proximity circles, and the election of a merged set's leader
// (docs/method.md "Proximity sets and reunion").
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/angle.h"
#include "geometry/clear_path.h"
#include "method/unification.h"

namespace shoal {
namespace {

constexpr double kRp = 0.12;  // the default proximity radius: circles overlap below 0.24 m

RobotState at(RobotId id, double x, double y, double theta = 0) {
  RobotState st;
  st.id = id;
  st.pose = {x, y, theta};
  return st;
}

/// A robot at (x, y) heading straight at the target.
RobotState facing(RobotId id, double x, double y, const Vec2& target) {
  return at(id, x, y, std::atan2(target.y() - y, target.x() - x));
}

// ---------------------------------------------------------------- proximity sets

TEST(Unification, ChainsAreTransitive) {
  // Neighbours 0.2 m apart (< 2 r_p): one set, although the ends are 0.8 m apart.
  const std::vector<RobotState> chain = {at(1, 0.0, 0), at(2, 0.2, 0), at(3, 0.4, 0), at(4, 0.6, 0),
                                         at(5, 0.8, 0)};
  const std::vector<int> sets = proximity_sets(chain, kRp);
  EXPECT_EQ(sets, (std::vector<int>{0, 0, 0, 0, 0}));
  EXPECT_EQ(set_count(sets), 1);
  // Transitive whatever the input order (the chain shuffled).
  const std::vector<RobotState> shuffled = {chain[4], chain[0], chain[2], chain[1], chain[3]};
  EXPECT_EQ(proximity_sets(shuffled, kRp), (std::vector<int>{0, 0, 0, 0, 0}));
}

TEST(Unification, OverlapIsStrictlyBelowTwoRadii) {
  EXPECT_EQ(set_count(proximity_sets({at(1, 0, 0), at(2, 0.2399, 0)}, kRp)), 1);
  EXPECT_EQ(set_count(proximity_sets({at(1, 0, 0), at(2, 0.2401, 0)}, kRp)), 2);
  EXPECT_EQ(set_count(proximity_sets({at(1, 0, 0), at(2, 0.2401, 0)}, 0.1201)), 1);
  // Diagonal distance, not per-axis.
  EXPECT_EQ(set_count(proximity_sets({at(1, 0, 0), at(2, 0.17, 0.17)}, kRp)), 2);
  EXPECT_EQ(set_count(proximity_sets({at(1, 0, 0), at(2, 0.16, 0.16)}, kRp)), 1);
}

TEST(Unification, TwoFarGroupsGiveTwoSetsNumberedByFirstMember) {
  // Group B (x ~ 2) comes first in the input, so it is set 0.
  const std::vector<RobotState> robots = {at(1, 2.0, 0.0),  at(2, 0.0, 0.0), at(3, 2.1, 0.1),
                                          at(4, 0.1, -0.1), at(5, 0.0, 0.2), at(6, 2.0, -0.2)};
  const std::vector<int> sets = proximity_sets(robots, kRp);
  EXPECT_EQ(sets, (std::vector<int>{0, 1, 0, 1, 1, 0}));
  EXPECT_EQ(set_count(sets), 2);
}

TEST(Unification, LostRobotsGetMinusOneAndBridgeNothing) {
  // Robot 2 would link 1 and 3 (0.2 m each side, 0.4 m between them); lost, it does not.
  std::vector<RobotState> robots = {at(1, 0.0, 0), at(2, 0.2, 0), at(3, 0.4, 0)};
  robots[1].lost = true;
  std::vector<int> sets = proximity_sets(robots, kRp);
  EXPECT_EQ(sets, (std::vector<int>{0, -1, 1}));
  EXPECT_EQ(set_count(sets), 2);
  // A lost first robot does not take a set number: numbering starts at the first live one.
  robots = {at(1, 0.0, 0), at(2, 5.0, 0), at(3, 5.1, 0)};
  robots[0].lost = true;
  sets = proximity_sets(robots, kRp);
  EXPECT_EQ(sets, (std::vector<int>{-1, 0, 0}));
  EXPECT_EQ(set_count(sets), 1);
  // Everyone lost: no set at all.
  for (auto& r : robots) r.lost = true;
  EXPECT_EQ(proximity_sets(robots, kRp), (std::vector<int>{-1, -1, -1}));
  EXPECT_EQ(set_count(proximity_sets(robots, kRp)), 0);
}

TEST(Unification, SetCount) {
  EXPECT_EQ(set_count({}), 0);
  EXPECT_EQ(set_count({-1, -1}), 0);
  EXPECT_EQ(set_count({0}), 1);
  EXPECT_EQ(set_count({0, 1, 0, 2, -1}), 3);
  EXPECT_TRUE(proximity_sets({}, kRp).empty());
}

// ---------------------------------------------------------------- set leader

TEST(Unification, SingleMemberElectsItself) {
  const std::vector<RobotState> robots = {at(1, 0, 0), at(2, 5, 5, kPi), at(3, 1, 1)};
  EXPECT_EQ(elect_set_leader(robots, {1}, {0.0, 0.0}), 1u);
  // Even standing on the target (distance 0, no heading to it).
  EXPECT_EQ(elect_set_leader(robots, {0}, {0.0, 0.0}), 0u);
}

TEST(Unification, ClosestToTargetWins) {
  const Vec2 target(2.0, 0.0);
  // All face the target: the heading terms are 0, the nearest wins.
  const std::vector<RobotState> robots = {facing(1, 0.0, 0.1, target), facing(2, 0.3, -0.1, target),
                                          facing(3, 0.1, 0.0, target)};
  EXPECT_EQ(elect_set_leader(robots, {0, 1, 2}, target), 1u);
  EXPECT_EQ(elect_set_leader(robots, {0, 2}, target), 2u);
}

TEST(Unification, BestHeadingWins) {
  const Vec2 target(2.0, 0.0);
  // Equally far (mirror images): the one heading at the target wins.
  std::vector<RobotState> robots = {facing(1, 0.0, 0.2, target), facing(2, 0.0, -0.2, target)};
  robots[0].pose.theta += 0.3;  // 0.3 rad off
  EXPECT_EQ(elect_set_leader(robots, {0, 1}, target), 1u);
  // Heading away from the target loses even when a little closer.
  robots = {at(1, 0.05, 0.0, kPi), facing(2, 0.0, 0.0, target)};
  EXPECT_EQ(elect_set_leader(robots, {0, 1}, target), 1u);
}

TEST(Unification, DistanceAndHeadingTradeOff) {
  const Vec2 target(1.0, 0.0);
  // f_j = (1/n)(d_j / max d + |heading error| / pi). Robot A: d = 1 (max), on
  // course: f = 1/2. Robot B: d = 0.6, e rad off: f = (0.6 + e / pi) / 2.
  // B wins while e < 0.4 pi, A beyond.
  const auto pick = [&](double e) {
    const std::vector<RobotState> robots = {facing(1, 0.0, 0.0, target), at(2, 0.4, 0.0, e)};
    return elect_set_leader(robots, {0, 1}, target);
  };
  EXPECT_EQ(pick(0.39 * kPi), 1u);
  EXPECT_EQ(pick(0.41 * kPi), 0u);
  EXPECT_EQ(pick(-0.41 * kPi), 0u);  // the heading error's sign does not matter
}

TEST(Unification, TiesGoToTheLowerRobotId) {
  const Vec2 target(2.0, 0.0);
  // Mirror images about the line to the target: equal distance, equal heading error.
  const std::vector<RobotState> robots = {facing(7, 0.0, 0.5, target), facing(3, 0.0, -0.5, target),
                                          at(9, -3.0, 0.0, kPi)};
  // Robot id 3 wins whatever its place in the member list.
  EXPECT_EQ(elect_set_leader(robots, {0, 1}, target), 1u);
  EXPECT_EQ(elect_set_leader(robots, {1, 0}, target), 1u);
  EXPECT_EQ(elect_set_leader(robots, {0, 1, 2}, target), 1u);
  // Two robots at the same spot and heading: the lower id.
  const std::vector<RobotState> twins = {at(8, 0.0, 0.0), at(4, 0.0, 0.0), at(6, 0.0, 0.0)};
  EXPECT_EQ(elect_set_leader(twins, {0, 1, 2}, target), 1u);
  EXPECT_EQ(elect_set_leader(twins, {2, 0}, target), 2u);
}

}  // namespace
}  // namespace shoal

// ---------------------------------------------------------------- reunion round a parked troop

namespace shoal {
namespace {

constexpr double kHard = 0.104;  // two body radii and the detour's margin

TEST(Unification, ReunionViaOnlyWhenTheStraightWayPassesAParkedRobot) {
  const Vec2 from(0, 0.3), slot(0, -0.3);
  // Parked well to the side: straight at the slot.
  EXPECT_FALSE(reunion_via(from, slot, {Vec2(0.3, 0)}, kHard));
  EXPECT_FALSE(reunion_via(from, slot, {}, kHard));
  // Parked on the way: a corner off to one side, from which the first leg and
  // the rest of the way keep the hard distance.
  const std::vector<Vec2> parked = {Vec2(0, 0)};
  const auto via = reunion_via(from, slot, parked, kHard);
  ASSERT_TRUE(via);
  EXPECT_GT(std::abs(via->x()), 0.05) << "the corner is not off the straight way";
  const double grid = 0.02;  // the plan's resolution
  EXPECT_GE(path_clearance(Polyline::straight(from, *via), parked), kHard - grid);
  EXPECT_GE((*via - parked[0]).norm(), kHard - grid);
}

TEST(Unification, ReunionViaIsNoneWhenNoWayExists) {
  // A ring of parked robots round the slot, too tight to pass: no corner (the
  // robot steers for its slot as before, its safety layer on).
  std::vector<Vec2> ring;
  for (int k = 0; k < 24; ++k)
    ring.push_back(Vec2(0.15 * std::cos(k * kPi / 12), -0.3 + 0.15 * std::sin(k * kPi / 12)));
  EXPECT_FALSE(reunion_via(Vec2(0, 0.3), Vec2(0, -0.3), ring, kHard));
}

}  // namespace
}  // namespace shoal
