// A reuniting robot closes on its slot without turning back (method/reunion.h).
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/angle.h"
#include "method/reunion.h"

namespace shoal {
namespace {

double off_route(const Vec2& from, const Vec2& to, const Vec2& route) {
  const Vec2 d = to - from;
  return std::abs(wrap_pi(std::atan2(d.y(), d.x()) - std::atan2(route.y(), route.x())));
}

TEST(ReunionAim, ASlotAheadWithinTheTurnIsSteeredForByTheFormationLaw) {
  const Vec2 route(1, 0);
  EXPECT_FALSE(reunion_aim({0, 0}, {0.3, 0.1}, route));
  EXPECT_FALSE(reunion_aim({0, 0}, {0.3, -0.3 * std::tan(kMaxReunionTurn) + 1e-6}, route));
}

TEST(ReunionAim, ASlotFarAcrossIsClosedOnAtTheMostTurnedLine) {
  const Vec2 route(1, 0);
  const Vec2 at(0, 0), slot(0.05, -0.4);
  const auto aim = reunion_aim(at, slot, route);
  ASSERT_TRUE(aim);
  EXPECT_FALSE(aim->slot_behind);
  EXPECT_NEAR(off_route(at, aim->point, route), kMaxReunionTurn, 1e-12);
  EXPECT_NEAR(aim->point.y(), slot.y(), 1e-12);  // on the slot's line
}

TEST(ReunionAim, ASlotBehindIsWaitedForAheadNotTurnedBackTo) {
  const Vec2 route(std::cos(0.4), std::sin(0.4));  // any route direction
  const Vec2 at(1.0, 1.0);
  const Vec2 across(-route.y(), route.x());
  // (behind, across) in the route's frame
  for (const Vec2& rel : {Vec2(-0.3, 0.0), Vec2(-0.1, 0.4), Vec2(-0.2, -0.05)}) {
    const Vec2 slot = at + rel.x() * route + rel.y() * across;
    const auto aim = reunion_aim(at, slot, route);
    ASSERT_TRUE(aim) << rel.transpose();
    EXPECT_TRUE(aim->slot_behind);
    EXPECT_LE(off_route(at, aim->point, route), kMaxReunionTurn + 1e-12) << rel.transpose();
  }
}

}  // namespace
TEST(ReunionAim, ASlotBehindComesUpNoFasterThanItsAnchorDrives) {
  const double cruise = 0.08, v_max = 0.129;
  const auto behind = reunion_aim({0, 0}, {-0.3, 0.1}, {1, 0});
  ASSERT_TRUE(behind);
  EXPECT_DOUBLE_EQ(behind->speed(cruise, v_max, cruise), kAbreastSpeedShare * cruise);
  EXPECT_DOUBLE_EQ(behind->speed(cruise, v_max, 0.04), kAbreastSpeedShare * 0.04);
  // An anchor that stands (held up): the robot waits where it is rather than
  // drive on ahead of its troop for good.
  EXPECT_DOUBLE_EQ(behind->speed(cruise, v_max, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(behind->speed(cruise, v_max, 2 * cruise), kAbreastSpeedShare * cruise);
  const auto across = reunion_aim({0, 0}, {0.05, -0.4}, {1, 0});
  ASSERT_TRUE(across);
  EXPECT_DOUBLE_EQ(across->speed(cruise, v_max, 0.0), v_max);  // a slot ahead is closed on
}

}  // namespace shoal
