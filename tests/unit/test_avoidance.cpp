// Unit tests of core/control/avoidance: local collision avoidance on the
// robot's rays (docs/method.md "The laws").
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "control/avoidance.h"
#include "control/drive.h"
#include "geometry/angle.h"

namespace shoal {
namespace {

// ----------------------------------------------------------- avoidance

RayReadings clear_rays(double range = 0.10) {
  RayReadings r;
  r.fill(range);
  return r;
}

TEST(Avoidance, InactiveWhenNothingClose) {
  const AvoidanceParams p;
  const Twist desired{0.08, 0.3};
  RayReadings rays = clear_rays();
  rays[1] = 0.03;  // seen, but beyond d_avoid
  rays[6] = p.d_avoid;
  const Avoided a = avoid_collisions(desired, rays, p);
  EXPECT_FALSE(a.active);
  EXPECT_EQ(a.u, desired);
}

TEST(Avoidance, FrontLeftObstacleTurnsRightAndSlows) {
  const AvoidanceParams p;
  const Twist desired{0.08, 0.0};
  RayReadings rays = clear_rays();
  rays[0] = 0.01;  // +0.30 rad: front-left, halfway into d_avoid
  const Avoided a = avoid_collisions(desired, rays, p);
  EXPECT_TRUE(a.active);
  EXPECT_LT(a.u.w, desired.w);
  EXPECT_LT(a.u.v, desired.v);
  EXPECT_GE(a.u.v, 0);
  // Closer means a stronger reaction.
  rays[0] = 0.002;
  const Avoided b = avoid_collisions(desired, rays, p);
  EXPECT_LT(b.u.w, a.u.w);
  EXPECT_LT(b.u.v, a.u.v);
  // Mirror on the right turns left.
  RayReadings right = clear_rays();
  right[7] = 0.01;  // -0.30 rad
  const Avoided c = avoid_collisions(desired, right, p);
  EXPECT_TRUE(c.active);
  EXPECT_GT(c.u.w, desired.w);
  EXPECT_NEAR(c.u.w, -a.u.w, 1e-15);
}

TEST(Avoidance, TurnsAwayFromTheNearerSide) {
  const AvoidanceParams p;
  RayReadings rays = clear_rays();
  rays[1] = 0.015;  // front-left at 0.80
  rays[6] = 0.005;  // front-right at -0.80, nearer
  EXPECT_GT(avoid_collisions({0.05, 0.0}, rays, p).u.w, 0);
  // A desired turn toward the obstacle is reduced.
  RayReadings left = clear_rays();
  left[2] = 0.0;  // abeam left, touching
  const Avoided a = avoid_collisions({0.05, 1.0}, left, p);
  EXPECT_LT(a.u.w, 1.0);
  // Abeam obstacles do not slow the robot: it can drive past them.
  EXPECT_DOUBLE_EQ(a.u.v, 0.05);
}

// However hard its route or formation pulls toward something seen ahead or
// abeam and near, the robot turns away from it: added to the turn away, a
// strong pull outweighed it and the robot slid along a troop-mate into
// contact. What it barely sees leaves the pull almost whole (dropped whole, a
// robot stopped turning away from one ahead on its other side). Toward
// something behind it, the desired turn is kept (driving on moves it away).
TEST(Avoidance, NeverTurnsTowardWhatItSeesAheadOrAbeam) {
  const AvoidanceParams p;
  RayReadings right = clear_rays();
  right[5] = 0.0;  // abeam right (-1.57), touching
  const Avoided a = avoid_collisions({0.05, -3.0}, right, p);
  EXPECT_TRUE(a.active);
  EXPECT_GT(a.u.w, 0.0);
  RayReadings front_left = clear_rays();
  front_left[1] = 0.005;  // +0.80
  EXPECT_LT(avoid_collisions({0.05, 3.0}, front_left, p).u.w, 0.0);
  // Barely seen (just inside d_avoid), most of the desired turn is kept.
  RayReadings barely = clear_rays();
  barely[5] = 0.9 * p.d_avoid;
  EXPECT_LT(avoid_collisions({0.05, -3.0}, barely, p).u.w, -2.0);
  // A turn away already is kept, and the turn away added to it.
  EXPECT_GT(avoid_collisions({0.05, 0.5}, right, p).u.w, 0.5);
  RayReadings behind = clear_rays();
  behind[4] = 0.0;  // -2.64: behind on the right
  const Avoided b = avoid_collisions({0.05, -1.0}, behind, p);
  EXPECT_TRUE(b.active);
  EXPECT_LT(b.u.w, 0.0);
  EXPECT_GT(b.u.w, -1.0);
}

TEST(Avoidance, ContactAheadStopsAndNeverReverses) {
  const AvoidanceParams p;
  RayReadings rays = clear_rays();
  rays[0] = 0.0;
  rays[7] = 0.0;
  const Avoided a = avoid_collisions({0.08, 0.0}, rays, p);
  EXPECT_TRUE(a.active);
  EXPECT_EQ(a.u.v, 0.0);
  EXPECT_NE(a.u.w, 0.0);  // symmetric: a definite side (right) is chosen
  EXPECT_LT(a.u.w, 0.0);
  // A reverse demand is not passed through while avoiding.
  EXPECT_GE(avoid_collisions({-0.05, 0.0}, rays, p).u.v, 0.0);
}

TEST(Avoidance, StopsShortOfContactWithWhatItSeesAhead) {
  // It stops with 30 % of d_avoid still free, not at contact: a robot pushed
  // on by its formation or its route would otherwise end touching.
  const AvoidanceParams p;
  const auto ahead = [&](double free) {
    RayReadings rays = clear_rays();
    rays[0] = free;
    rays[7] = free;
    return avoid_collisions({0.08, 0.0}, rays, p).u.v;
  };
  EXPECT_EQ(ahead(0.3 * p.d_avoid), 0.0);
  EXPECT_EQ(ahead(0.1 * p.d_avoid), 0.0);
  const double half = ahead(0.5 * p.d_avoid);
  EXPECT_GT(half, 0.0);
  EXPECT_LT(half, 0.08);
  // One step at that speed closes less than the free distance it sees.
  EXPECT_LT(half * 0.05, 0.5 * p.d_avoid);
}

TEST(Avoidance, NeverProducesNaN) {
  const AvoidanceParams p;
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> values = {0.0, -0.01, -inf, inf, nan, 1e-300, 0.019999, 0.5};
  for (double v0 : values) {
    for (double v1 : values) {
      RayReadings rays = clear_rays();
      rays[0] = v0;
      rays[5] = v1;
      rays[3] = v1;
      for (const Twist d : {Twist{0.08, 0.0}, Twist{0.0, 0.0}, Twist{0.129, -4.0}}) {
        const Avoided a = avoid_collisions(d, rays, p);
        EXPECT_TRUE(std::isfinite(a.u.v) && std::isfinite(a.u.w)) << v0 << " " << v1;
        EXPECT_GE(a.u.v, 0.0);
        const Twist s = saturate(a.u, DriveLimits{});
        EXPECT_TRUE(std::isfinite(s.v) && std::isfinite(s.w));
      }
    }
  }
}

}  // namespace
}  // namespace shoal
