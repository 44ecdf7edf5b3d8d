// Unit tests of core/formation: named shapes, axle positions and the slots of
// a troop relative to a stand-in leader (succession).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "control/sbc.h"
#include "control/unicycle.h"
#include "formation/formation.h"
#include "geometry/angle.h"

namespace shoal {
namespace {

constexpr double kD = 0.03;

void expect_axles(const std::vector<Vec2>& got, const std::vector<Vec2>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i)
    EXPECT_NEAR((got[i] - want[i]).norm(), 0, 1e-12) << "robot " << i;
}

TEST(Formation, WedgeOfSixFollowers) {
  const double s = 0.1;
  const Formation f = make_formation("wedge", 6, s, kD);
  EXPECT_EQ(f.shape, "wedge");
  ASSERT_EQ(f.slots.size(), 6u);
  // Leader, then rank 1 left/right, rank 2 left/right, rank 3 left/right.
  expect_axles(formation_axles(f, kD), {{0, 0},
                                        {-s, s},
                                        {-s, -s},
                                        {-2 * s, 2 * s},
                                        {-2 * s, -2 * s},
                                        {-3 * s, 3 * s},
                                        {-3 * s, -3 * s}});
  // Slots are polar forms of the control points q + (d, 0).
  EXPECT_NEAR(f.slots[0].l, std::hypot(-s + kD, s), 1e-15);
  EXPECT_NEAR(f.slots[0].psi, std::atan2(s, -s + kD), 1e-15);
  EXPECT_GT(f.slots[0].psi, kPi / 2);   // behind-left
  EXPECT_LT(f.slots[1].psi, -kPi / 2);  // behind-right
  EXPECT_NEAR(f.slots[1].psi, -f.slots[0].psi, 1e-15);
}

TEST(Formation, LineAndColumn) {
  const double s = 0.12;
  expect_axles(formation_axles(make_formation("line", 4, s, kD), kD),
               {{0, 0}, {0, s}, {0, -s}, {0, 2 * s}, {0, -2 * s}});
  const Formation col = make_formation("column", 3, s, kD);
  expect_axles(formation_axles(col, kD), {{0, 0}, {-s, 0}, {-2 * s, 0}, {-3 * s, 0}});
  for (const Slot& sl : col.slots) EXPECT_NEAR(std::abs(sl.psi), kPi, 1e-15);
  EXPECT_NEAR(col.slots[0].l, s - kD, 1e-15);  // control point d ahead of the axle
}

TEST(Formation, UnknownAndCustomShapesRejected) {
  EXPECT_THROW(make_formation("circle", 3, 0.1, kD), std::invalid_argument);
  EXPECT_THROW(make_formation("custom", 3, 0.1, kD), std::invalid_argument);
  EXPECT_THROW(make_formation("blob", 0, 0.1, kD), std::invalid_argument);
  EXPECT_TRUE(make_formation("wedge", 0, 0.1, kD).slots.empty());
}

TEST(Formation, SlotsPlaceFollowersOnTheirAxles) {
  // With the leader at a world pose, each follower standing at its axle
  // position (heading like the leader) has its control point exactly at
  // slot_point(): the slots are measured to the control point.
  const Formation f = make_formation("wedge", 4, 0.1, kD);
  const Pose2 leader{0.4, -0.3, 0.8};
  const auto axles = formation_axles(f, kD);
  for (std::size_t i = 0; i < f.slots.size(); ++i) {
    const Vec2 w = leader.position() + rotate(axles[i + 1], leader.theta);
    const Pose2 follower{w.x(), w.y(), leader.theta};
    EXPECT_NEAR((control_point(follower, kD) - slot_point(leader, f.slots[i])).norm(), 0, 1e-12);
  }
}

TEST(Formation, SlotRelativeToStandInLeaderMatchesAxleDifferences) {
  const Formation f = make_formation("wedge", 6, 0.1, kD);
  const auto axles = formation_axles(f, kD);
  for (std::size_t m : {std::size_t{1}, std::size_t{3}}) {
    for (std::size_t j = 0; j < axles.size(); ++j) {
      if (j == m) continue;
      const Slot r = slot_relative(f, m, j, kD);
      const Vec2 back = r.l * Vec2(std::cos(r.psi), std::sin(r.psi)) - Vec2(kD, 0);
      EXPECT_NEAR((back - (axles[j] - axles[m])).norm(), 0, 1e-12) << m << "->" << j;
    }
  }
  // The original leader relative to follower 1 (at (-0.1, 0.1)): ahead-right.
  const Slot lead = slot_relative(f, 1, 0, kD);
  EXPECT_NEAR(lead.l, std::hypot(0.1 + kD, -0.1), 1e-12);
  EXPECT_NEAR(lead.psi, std::atan2(-0.1, 0.1 + kD), 1e-12);
  // Relative to the original leader, slot_relative gives back the slots.
  for (std::size_t j = 1; j < axles.size(); ++j) {
    EXPECT_NEAR(slot_relative(f, 0, j, kD).l, f.slots[j - 1].l, 1e-12);
    EXPECT_NEAR(wrap_pi(slot_relative(f, 0, j, kD).psi - f.slots[j - 1].psi), 0, 1e-12);
  }
  EXPECT_THROW(slot_relative(f, 0, 7, kD), std::out_of_range);
}

TEST(Formation, StandInLeaderKeepsTheShape) {
  // Succession in action: robot 1 leads; the others follow it with slots from
  // slot_relative; robots standing at their axle positions are on their slots.
  const Formation f = make_formation("wedge", 4, 0.1, kD);
  const auto axles = formation_axles(f, kD);
  const std::size_t m = 1;
  const Pose2 new_leader{1.0, 2.0, -0.5};
  for (std::size_t j = 0; j < axles.size(); ++j) {
    if (j == m) continue;
    const Vec2 w = new_leader.position() + rotate(axles[j] - axles[m], new_leader.theta);
    const Pose2 robot{w.x(), w.y(), new_leader.theta};
    EXPECT_NEAR(
        (control_point(robot, kD) - slot_point(new_leader, slot_relative(f, m, j, kD))).norm(), 0,
        1e-12);
  }
}

}  // namespace
}  // namespace shoal
