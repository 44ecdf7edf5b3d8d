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
}  // namespace shoal
