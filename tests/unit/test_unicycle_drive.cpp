// Unit tests of core/control's unicycle and drive: exact unicycle integration
// and curvature-keeping wheel saturation (docs/method.md "The laws").
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "control/drive.h"
#include "control/unicycle.h"
#include "epuck.h"
#include "geometry/angle.h"

namespace shoal {
namespace {

using test::kHalfAxle;

// ------------------------------------------------------------ unicycle

TEST(Unicycle, ArcMatchesClosedForm) {
  const Pose2 p{0.3, -0.2, 0.7};
  const Twist u{0.1, 0.8};
  for (double dt : {0.01, 0.05, 1.0, 5.0}) {
    const Pose2 q = integrate_unicycle(p, u, dt);
    const double r = u.v / u.w;
    EXPECT_NEAR(q.x, p.x + r * (std::sin(p.theta + u.w * dt) - std::sin(p.theta)), 1e-12);
    EXPECT_NEAR(q.y, p.y - r * (std::cos(p.theta + u.w * dt) - std::cos(p.theta)), 1e-12);
    EXPECT_NEAR(wrap_pi(q.theta - (p.theta + u.w * dt)), 0, 1e-12);
    // The robot stays on its circle of radius v / w about the centre.
    const Vec2 centre = p.position() + r * Vec2(-std::sin(p.theta), std::cos(p.theta));
    EXPECT_NEAR((q.position() - centre).norm(), r, 1e-12);
  }
}

TEST(Unicycle, RightTurnArcAndFullCircle) {
  const Pose2 p{0, 0, 0};
  const Twist u{0.08, -0.16};  // radius 0.5 m, clockwise
  const Pose2 half = integrate_unicycle(p, u, kPi / 0.16);
  EXPECT_NEAR(half.x, 0, 1e-12);
  EXPECT_NEAR(half.y, -1.0, 1e-12);
  EXPECT_NEAR(std::abs(wrap_pi(half.theta)), kPi, 1e-12);
  // Many small steps compose exactly into the same arc.
  Pose2 q = p;
  for (int i = 0; i < 400; ++i) q = integrate_unicycle(q, u, 2 * kPi / 0.16 / 400);
  EXPECT_NEAR(q.x, 0, 1e-10);
  EXPECT_NEAR(q.y, 0, 1e-10);
  EXPECT_NEAR(wrap_pi(q.theta), 0, 1e-10);
}

TEST(Unicycle, StraightWhenNoTurn) {
  const Pose2 p{1, 2, -0.4};
  const Pose2 q = integrate_unicycle(p, {0.1, 0.0}, 3.0);
  EXPECT_NEAR(q.x, 1 + 0.3 * std::cos(-0.4), 1e-15);
  EXPECT_NEAR(q.y, 2 + 0.3 * std::sin(-0.4), 1e-15);
  EXPECT_NEAR(q.theta, -0.4, 1e-15);
  // Turning on the spot: position unchanged.
  const Pose2 spin = integrate_unicycle(p, {0.0, 1.0}, 0.5);
  EXPECT_DOUBLE_EQ(spin.x, 1);
  EXPECT_DOUBLE_EQ(spin.y, 2);
  EXPECT_NEAR(spin.theta, 0.1, 1e-15);
}

TEST(Unicycle, TinyTurnIsContinuousWithStraightAndArc) {
  const Pose2 p{0, 0, 0.3};
  const double dt = 0.05;
  const Pose2 straight = integrate_unicycle(p, {0.1, 0.0}, dt);
  for (double w : {1e-14, 1e-11, 1e-9, 1e-8, 1e-6}) {
    const Pose2 q = integrate_unicycle(p, {0.1, w}, dt);
    // Closed form of the arc, evaluated stably: chord along the mid heading.
    const double h = 0.5 * w * dt;
    const double exact_x = 0.1 * dt * std::cos(p.theta + h);
    const double exact_y = 0.1 * dt * std::sin(p.theta + h);
    EXPECT_NEAR(q.x, exact_x, 1e-16) << w;
    EXPECT_NEAR(q.y, exact_y, 1e-16) << w;
    // Continuous with the straight line: the deviation is O(w).
    EXPECT_LE((q.position() - straight.position()).norm(), 0.1 * dt * std::abs(w) * dt + 1e-17);
  }
  // Both sides of the |w dt| = 1e-9 switch match the textbook closed form.
  for (double wdt : {0.99e-9, 1.01e-9, -0.99e-9, -1.01e-9}) {
    const double w = wdt / dt;
    const Pose2 q = integrate_unicycle(p, {0.1, w}, dt);
    const double r = 0.1 / w;
    // Cancellation in the textbook form costs ~1e-17 / (w dt) relative.
    EXPECT_NEAR(q.x, r * (std::sin(p.theta + wdt) - std::sin(p.theta)), 1e-9) << wdt;
    EXPECT_NEAR(q.y, -r * (std::cos(p.theta + wdt) - std::cos(p.theta)), 1e-9) << wdt;
    EXPECT_NEAR(q.x, 0.1 * dt * std::cos(p.theta + wdt / 2), 1e-16) << wdt;
  }
}

// --------------------------------------------------------------- drive

TEST(Drive, WheelsRoundTrip) {
  const double b = kHalfAxle;
  const WheelSpeeds s = to_wheels({0.1, 2.0}, b);
  EXPECT_NEAR(s.left, 0.1 - 0.053, 1e-15);
  EXPECT_NEAR(s.right, 0.1 + 0.053, 1e-15);
  for (const Twist u : {Twist{0.1, 2.0}, Twist{-0.05, 0.3}, Twist{0, -1}, Twist{0.129, 0}}) {
    const Twist r = from_wheels(to_wheels(u, b), b);
    EXPECT_NEAR(r.v, u.v, 1e-15);
    EXPECT_NEAR(r.w, u.w, 1e-13);
  }
}

TEST(Drive, SaturationKeepsCurvatureWithinLimit) {
  const DriveLimits lim;
  const double b = lim.half_axle;
  // Inside every limit: unchanged.
  EXPECT_EQ(saturate({0.05, 0.5}, lim), (Twist{0.05, 0.5}));
  // Too fast for a wheel or for v_max: scaled, curvature unchanged.
  for (const Twist u : {Twist{0.2, 1.0}, Twist{0.2, -3.0}, Twist{0.12, 4.0}, Twist{0.5, 0.0},
                        Twist{0.3, 0.3 / b}}) {
    const Twist s = saturate(u, lim);
    const WheelSpeeds ws = to_wheels(s, b);
    EXPECT_LE(std::max(std::abs(ws.left), std::abs(ws.right)), lim.wheel_speed_max + 1e-15);
    EXPECT_LE(s.v, lim.v_max + 1e-15);
    EXPECT_NEAR(s.w * u.v, s.v * u.w, 1e-12);  // w/v ratio kept
    EXPECT_GT(s.v, 0);
    // One limit is active (not over-scaled).
    const bool at_limit =
        std::abs(std::max(std::abs(ws.left), std::abs(ws.right)) - lim.wheel_speed_max) < 1e-12 ||
        std::abs(s.v - lim.v_max) < 1e-12;
    EXPECT_TRUE(at_limit);
  }
}

TEST(Drive, SaturationCapsCurvatureAtOneOverB) {
  DriveLimits lim;
  const double b = lim.half_axle;
  const Twist s = saturate({0.05, 10.0}, lim);  // kappa = 200 > 1/b
  EXPECT_NEAR(s.w / s.v, 1.0 / b, 1e-9);
  EXPECT_NEAR(s.v, 0.05, 1e-15);
  EXPECT_GE(to_wheels(s, b).left, -1e-15);  // the inner wheel is stopped, not reversed
  const Twist r = saturate({0.05, -10.0}, lim);
  EXPECT_NEAR(r.w / r.v, -1.0 / b, 1e-9);
  // Capped, then scaled: a fast tight turn keeps kappa = 1/b.
  const Twist f = saturate({0.2, 50.0}, lim);
  EXPECT_NEAR(f.w / f.v, 1.0 / b, 1e-9);
  EXPECT_LE(to_wheels(f, b).right, lim.wheel_speed_max + 1e-15);
  // A turn on the spot (v = 0) is not allowed.
  EXPECT_EQ(saturate({0.0, 1.0}, lim), (Twist{0, 0}));
}

TEST(Drive, SaturationStopsOnReverse) {
  const DriveLimits lim;
  EXPECT_EQ(saturate({-0.05, 0.0}, lim), (Twist{0, 0}));
  EXPECT_EQ(saturate({-0.05, 1.0}, lim), (Twist{0, 0}));
  EXPECT_EQ(saturate({-1e-9, -0.3}, lim), (Twist{0, 0}));
}

TEST(Drive, SaturationRespectsCustomLimits) {
  DriveLimits lim;
  lim.v_max = 0.05;
  const Twist s = saturate({0.1, 0.2}, lim);
  EXPECT_NEAR(s.v, 0.05, 1e-15);
  EXPECT_NEAR(s.w, 0.1, 1e-15);
  lim.v_max = 1.0;
  lim.wheel_speed_max = 0.06;
  const Twist t = saturate({0.1, 1.0}, lim);  // right wheel 0.1265 -> 0.06
  EXPECT_NEAR(to_wheels(t, lim.half_axle).right, 0.06, 1e-15);
  EXPECT_NEAR(t.w / t.v, 10.0, 1e-12);
}

TEST(Drive, SpeedCeiling) {
  const DriveLimits lim;
  EXPECT_DOUBLE_EQ(speed_ceiling(0, lim), 0.129);
  EXPECT_NEAR(speed_ceiling(10, lim), 0.129 / (1 + 0.265), 1e-15);
  EXPECT_NEAR(speed_ceiling(-10, lim), 0.129 / (1 + 0.265), 1e-15);
  // At kappa = 1/b the outer wheel runs at 2 v: the ceiling is half the wheel limit.
  EXPECT_NEAR(speed_ceiling(1 / lim.half_axle, lim), 0.129 / 2, 1e-15);
  // Driving at the ceiling puts the outer wheel exactly at its limit.
  const double k = 7.0, v = speed_ceiling(k, lim);
  EXPECT_NEAR(to_wheels({v, k * v}, lim.half_axle).right, lim.wheel_speed_max, 1e-15);
}

}  // namespace
}  // namespace shoal
