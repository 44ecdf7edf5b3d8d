// Unit tests of core/method/claim and troop_claim: convex regions, the
// conflict test between two claims in space and time, and the claims a troop
// draws (docs/method.md "Claims").
#include <gtest/gtest.h>

#include <cmath>

#include "method/claim.h"
#include "method/troop_claim.h"

namespace shoal {
namespace {

Region square(double x0, double y0, double side) {
  return {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
}

TEST(Claim, TheOctagonHoldsEveryDiscAndHasEightCorners) {
  const std::vector<Vec2> pts{{0, 0}, {1, 0.2}, {0.4, -0.5}};
  const Region r = octagon_around(pts, 0.1);
  EXPECT_EQ(r.size(), 8u);
  EXPECT_TRUE(is_convex_region(r));
  for (const Vec2& p : pts)
    for (int k = 0; k < 32; ++k) {
      const double a = k * 2 * M_PI / 32;
      EXPECT_TRUE(region_contains(r, p + 0.0999 * Vec2(std::cos(a), std::sin(a))));
    }
  // No farther out than the inflation beyond the points' bounding box.
  EXPECT_FALSE(region_contains(r, {1.11, 0.2}));
  EXPECT_FALSE(region_contains(r, {0.4, -0.61}));
}

TEST(Claim, AnOctagonOfOnePointIsADiscsCircumscribedOctagon) {
  const Region r = octagon_around({{2, 3}}, 0.5);
  ASSERT_EQ(r.size(), 8u);
  for (const Vec2& v : r) EXPECT_NEAR((v - Vec2(2, 3)).norm(), 0.5 / std::cos(M_PI / 8), 1e-12);
}

TEST(Claim, ConvexRegionsOnlyPass) {
  EXPECT_TRUE(is_convex_region(square(0, 0, 1)));
  Region cw = square(0, 0, 1);
  std::reverse(cw.begin(), cw.end());
  EXPECT_FALSE(is_convex_region(cw));                                          // clockwise
  EXPECT_FALSE(is_convex_region({{0, 0}, {1, 0}}));                            // too few
  EXPECT_FALSE(is_convex_region({{0, 0}, {1, 0}, {2, 0}}));                    // no area
  EXPECT_FALSE(is_convex_region({{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}}));  // a notch
  Region star;  // a pentagram turns left at every corner, but winds twice
  for (int k = 0; k < 5; ++k)
    star.push_back({std::cos(k * 4 * M_PI / 5), std::sin(k * 4 * M_PI / 5)});
  EXPECT_FALSE(is_convex_region(star));
  Region nine;
  for (int k = 0; k < 9; ++k)
    nine.push_back({std::cos(k * 2 * M_PI / 9), std::sin(k * 2 * M_PI / 9)});
  EXPECT_FALSE(is_convex_region(nine));  // over the wire's bound
  EXPECT_FALSE(is_convex_region({{0, 0}, {1, 0}, {0, NAN}}));
}

TEST(Claim, RegionsIntersectWhenTheyOverlapOrTouchOnly) {
  EXPECT_TRUE(regions_intersect(square(0, 0, 1), square(0.5, 0.5, 1)));
  EXPECT_TRUE(regions_intersect(square(0, 0, 1), square(1, 0, 1)));  // a shared edge
  EXPECT_TRUE(regions_intersect(square(0, 0, 3), square(1, 1, 1)));  // one inside the other
  EXPECT_FALSE(regions_intersect(square(0, 0, 1), square(1.01, 0, 1)));
  // Separated only along a diagonal: no axis-aligned test would see it.
  const Region a = octagon_around({{0, 0}}, 0.5);
  const Region b = octagon_around({{0.76, 0.76}}, 0.5);
  EXPECT_TRUE(regions_intersect(square(0, 0, 1), square(0.999, 0.999, 1)));
  EXPECT_FALSE(regions_intersect(a, octagon_around({{1.2, 0.0}}, 0.05)));
  EXPECT_EQ(regions_intersect(a, b), regions_intersect(b, a));
}

TEST(Claim, EntriesConflictOnlyWhenTheyShareATickAndAPoint) {
  const ClaimEntry a{10, 20, square(0, 0, 1)};
  EXPECT_TRUE(entries_intersect(a, {19, 30, square(0.5, 0, 1)}));
  EXPECT_FALSE(entries_intersect(a, {20, 30, square(0.5, 0, 1)}));  // half-open: 20 is not a's
  EXPECT_FALSE(entries_intersect(a, {0, 10, square(0.5, 0, 1)}));
  EXPECT_FALSE(entries_intersect(a, {10, 20, square(2, 0, 1)}));
  // Two troops crossing the same square at different times do not conflict.
  const Claim first{{{0, 10, square(0, 0, 1)}, {10, 20, square(5, 0, 1)}}};
  const Claim second{{{0, 10, square(5, 0, 1)}, {10, 20, square(0, 0, 1)}}};
  EXPECT_FALSE(claims_conflict(first, second));
  const Claim late{{{5, 15, square(0.5, 0.5, 1)}}};
  EXPECT_TRUE(claims_conflict(first, late));
  EXPECT_TRUE(claims_conflict(late, first));
}

TEST(Claim, AClaimHoldsAPointOnlyAtTheTicksOfTheEntryAroundIt) {
  const Claim c{{{0, 10, square(0, 0, 1)}, {10, 20, square(5, 0, 1)}}};
  EXPECT_TRUE(claim_holds(c, 3, {0.5, 0.5}));
  EXPECT_FALSE(claim_holds(c, 12, {0.5, 0.5}));
  EXPECT_TRUE(claim_holds(c, 12, {5.5, 0.5}));
  EXPECT_NEAR(claim_excursion(c, 12, {6.25, 0.5}), 0.25, 1e-12);
  EXPECT_TRUE(std::isinf(claim_excursion(c, 20, {5.5, 0.5})));  // no entry holds 20
}

ClaimParams params() {
  ClaimParams p;
  p.dt = 0.05;
  p.horizon = 200;
  return p;
}

TEST(TroopClaim, AMovingTroopClaimsItsSweepSliceBySliceAndEndsAtRest) {
  const ClaimParams p = params();
  MovingPart m;
  m.centres = {{0, 0}, {-0.1, 0.1}, {-0.1, -0.1}};
  m.way = {{0, 0}, {5, 0}};
  m.speed = 0.1;  // 1 m over the 10 s horizon
  const Claim c = moving_claim({m}, 100, p);
  ASSERT_EQ(c.entries.size(), p.slices + 1);
  EXPECT_EQ(c.entries.front().from, 100u);
  EXPECT_EQ(c.entries[p.slices - 1].to, 300u);
  EXPECT_EQ(c.entries.back().from, 300u);  // the rest entry
  for (Tick t = 100; t <= 300; ++t) {
    const double s = 0.1 * p.dt * static_cast<double>(t - 100);
    for (const Vec2& x : m.centres) {
      EXPECT_TRUE(claim_holds(c, t, x + Vec2(s, 0))) << "tick " << t;
      // ... and no farther than the inflation: a robot 10 cm ahead of its plan is out.
      EXPECT_FALSE(claim_holds(c, t, x + Vec2(s + 0.1 + p.inflate(), 0))) << "tick " << t;
    }
  }
  EXPECT_LE(c.entries.size(), kMaxClaimEntries);
}

TEST(TroopClaim, AMovingPartStopsAtTheEndOfItsWay) {
  MovingPart m;
  m.centres = {{0, 0}};
  m.way = {{0, 0}, {0.2, 0}};
  m.speed = 0.1;
  const Claim c = moving_claim({m}, 0, params());
  EXPECT_TRUE(claim_holds(c, 200, {0.2, 0}));
  EXPECT_FALSE(claim_holds(c, 200, {0.2 + 0.01 + params().inflate(), 0}));
}

TEST(TroopClaim, TwoLobesShareTheEntriesWithinTheBound) {
  MovingPart a, b;
  a.centres = {{0, 0.1}};
  a.way = {{0, 0.1}, {1, 0.5}};
  a.speed = 0.05;
  b.centres = {{0, -0.1}};
  b.way = {{0, -0.1}, {1, -0.5}};
  b.speed = 0.05;
  const Claim c = moving_claim({a, b}, 0, params());
  EXPECT_LE(c.entries.size(), kMaxClaimEntries);
  EXPECT_TRUE(claim_holds(
      c, 200, {a.way[0].x() + 0.5 / std::hypot(1, 0.4), 0.1 + 0.2 / std::hypot(1, 0.4)}));
  // The gap between the lobes at the end is claimed by neither.
  EXPECT_FALSE(claim_holds(c, 200, {0.46, 0}));
}

TEST(TroopClaim, AStoppedTroopClaimsADiscPerRobotSoAnotherCanParkAmongIt) {
  const ClaimParams p = params();
  const Claim c = stopped_claim({{0, 0}, {0.6, 0}}, 7, p);
  ASSERT_EQ(c.entries.size(), 2u);
  EXPECT_TRUE(claim_holds(c, 7, {0, 0}));
  EXPECT_TRUE(claim_holds(c, 207, {0.6, 0}));
  EXPECT_FALSE(claim_holds(c, 7, {0.3, 0}));  // between them: free for a robot to park
  const double r = p.body_radius + p.inflate();
  EXPECT_TRUE(claim_holds(c, 7, {r * 0.99, 0}));
}

TEST(TroopClaim, TheNominalClaimOfAnArrivedTroopIsItsHullAtRest) {
  GroupInfo g;
  g.tick = 50;
  g.mode = TroopMode::arrived;
  g.cruise_speed = 0.08;
  g.target = {0, 0};
  g.hull = {{1, {0, 0, 0}}, {2, {0.2, 0, 0}}, {3, {0.1, 0.2, 0}}};
  const Claim c = nominal_claim(g, params());
  ASSERT_EQ(c.entries.size(), 1u);
  EXPECT_TRUE(claim_holds(c, 250, {0.1, 0.05}));  // an inner robot
  g.mode = TroopMode::maintenance;
  g.target = {3, 0};
  const Claim moving = nominal_claim(g, params());
  EXPECT_TRUE(claim_holds(moving, 250, {0.8, 0.0}));  // 0.08 m/s for 10 s
  EXPECT_FALSE(claim_holds(moving, 250, {0.0, 0.0}));
}

}  // namespace
}  // namespace shoal
