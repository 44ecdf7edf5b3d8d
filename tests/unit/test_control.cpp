// Unit tests of core/control: exact unicycle integration, curvature-keeping
// saturation, the SBC formation law, the Frenet path follower, local collision
// avoidance and the energy model (docs/algorithm.md "The laws").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "control/avoidance.h"
#include "control/drive.h"
#include "control/energy.h"
#include "control/frenet.h"
#include "control/sbc.h"
#include "control/unicycle.h"
#include "geometry/angle.h"
#include "geometry/polyline.h"

namespace shoal {
namespace {

constexpr double kDeg = kPi / 180.0;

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
  const double b = 0.0265;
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

// ----------------------------------------------------------------- SBC

// l and psi of the formation law (docs/algorithm.md "Formation law"): from the leader's axle to the
// follower's control point, bearing from the leader's heading.
Slot measure(const Pose2& leader, const Pose2& follower, double d) {
  const Vec2 r = control_point(follower, d) - leader.position();
  return {r.norm(), wrap_pi(std::atan2(r.y(), r.x()) - leader.theta)};
}

TEST(Sbc, ControlPointAndSlotPoint) {
  const Pose2 f{1, 2, kPi / 2};
  EXPECT_NEAR((control_point(f, 0.03) - Vec2(1, 2.03)).norm(), 0, 1e-15);
  const Pose2 l{0, 0, kPi / 2};
  EXPECT_NEAR((slot_point(l, {0.1, kPi / 2}) - Vec2(-0.1, 0)).norm(), 0, 1e-15);
}

TEST(Sbc, LawGivesExactFirstOrderErrorDynamics) {
  // Before saturation the law makes l_dot = a1 (l_d - l) and
  // psi_dot = a2 (psi_d - psi): check by finite differences of one tiny step.
  SbcGains g;
  g.a1 = 1.3;
  g.a2 = 0.7;
  const Pose2 leader{0.1, -0.2, 0.4};
  const Twist lu{0.08, 0.16};
  const Pose2 follower{-0.05, 0.0, 0.9};
  const Slot slot{0.15, 2.5};
  const Twist u = sbc_law(leader, lu, follower, slot, g);
  const double h = 1e-6;
  const Slot m0 = measure(leader, follower, g.d);
  const Slot m1 =
      measure(integrate_unicycle(leader, lu, h), integrate_unicycle(follower, u, h), g.d);
  EXPECT_NEAR((m1.l - m0.l) / h, g.a1 * (slot.l - m0.l), 1e-6);
  EXPECT_NEAR(wrap_pi(m1.psi - m0.psi) / h, g.a2 * wrap_pi(slot.psi - m0.psi), 1e-5);
}

TEST(Sbc, LawMatchesClassicFormAwayFromSingularity) {
  const SbcGains g;
  const Pose2 leader{0, 0, 0.2};
  const Twist lu{0.07, 0.1};
  const Pose2 follower{-0.12, 0.07, 0.5};
  const Slot slot{0.15, 2.5};
  const Twist u = sbc_law(leader, lu, follower, slot, g);
  const Slot m = measure(leader, follower, g.d);
  const double gamma = leader.theta + m.psi - follower.theta;
  const double A = g.a1 * (slot.l - m.l) + lu.v * std::cos(m.psi);
  const double B = g.a2 * m.l * wrap_pi(slot.psi - m.psi) - lu.v * std::sin(m.psi) + m.l * lu.w;
  ASSERT_GT(std::abs(std::cos(gamma)), 0.1);
  const double rho = A / std::cos(gamma);
  const double w = std::cos(gamma) / g.d * (B + rho * std::sin(gamma));
  const double v = rho - g.d * w * std::tan(gamma);
  EXPECT_NEAR(u.v, v, 1e-12);
  EXPECT_NEAR(u.w, w, 1e-10);
}

TEST(Sbc, FollowerConvergesToSlotBehindCirclingLeader) {
  const SbcGains g;
  const DriveLimits lim;
  const Slot slot{0.15, 2.5};
  const double dt = 0.05;
  const Twist lu{0.08, 0.16};  // circle of radius 0.5 m
  Pose2 leader{0, 0, 0};
  // Start 5 cm off the slot: the control point displaced along the leader's
  // -y and +x, heading like the leader.
  const Vec2 target = slot_point(leader, slot) + Vec2(0.03, -0.04);
  Pose2 follower{target.x() - g.d, target.y(), 0.0};
  ASSERT_NEAR((control_point(follower, g.d) - slot_point(leader, slot)).norm(), 0.05, 1e-12);
  for (int k = 0; k < static_cast<int>(20.0 / dt); ++k) {
    const Twist u = sbc_command(leader, lu, follower, slot, g, lim);
    ASSERT_TRUE(std::isfinite(u.v) && std::isfinite(u.w));
    ASSERT_GE(u.v, 0);  // a follower never reverses
    follower = integrate_unicycle(follower, u, dt);
    leader = integrate_unicycle(leader, lu, dt);
  }
  const Slot m = measure(leader, follower, g.d);
  EXPECT_LT(std::abs(m.l - slot.l), 0.005);
  EXPECT_LT(std::abs(wrap_pi(m.psi - slot.psi)), 1.0 * kDeg);
}

TEST(Sbc, FollowerConvergesBehindStraightLeaderFromFarther) {
  const SbcGains g;
  const DriveLimits lim;
  const Slot slot{0.12, -2.6};
  const double dt = 0.05;
  const Twist lu{0.06, 0.0};
  Pose2 leader{0, 0, 0.3};
  Pose2 follower{-0.25, -0.15, 0.3};
  for (int k = 0; k < 600; ++k) {
    const Twist u = sbc_command(leader, lu, follower, slot, g, lim);
    follower = integrate_unicycle(follower, u, dt);
    leader = integrate_unicycle(leader, lu, dt);
  }
  const Slot m = measure(leader, follower, g.d);
  EXPECT_LT(std::abs(m.l - slot.l), 0.005);
  EXPECT_LT(std::abs(wrap_pi(m.psi - slot.psi)), 1.0 * kDeg);
}

TEST(Sbc, ReverseDemandTurnsForwardOnTightestArc) {
  const SbcGains g;
  const DriveLimits lim;
  const Pose2 leader{0, 0, 0};
  const Twist lu{0.0, 0.0};
  const Slot slot{0.15, kPi};  // straight behind the leader
  // Follower well ahead of its slot (control point 0.10 m in front of it),
  // facing the leader's way: the law demands v < 0.
  const Vec2 sp = slot_point(leader, slot);
  Pose2 ahead{sp.x() + 0.10 - g.d, sp.y() + 0.01, 0.0};
  ASSERT_LT(sbc_law(leader, lu, ahead, slot, g).v, 0);
  const Twist u = sbc_command(leader, lu, ahead, slot, g, lim);
  EXPECT_NEAR(u.v, lim.v_min, 1e-15);
  EXPECT_NEAR(std::abs(u.w), lim.v_min / lim.half_axle, 1e-12);
  // The slot is behind and to the right (its y is below): it turns right.
  EXPECT_LT(u.w, 0);
  // Mirror: slot behind and to the left -> turns left.
  Pose2 ahead_right{sp.x() + 0.10 - g.d, sp.y() - 0.01, 0.0};
  ASSERT_LT(sbc_law(leader, lu, ahead_right, slot, g).v, 0);
  EXPECT_GT(sbc_command(leader, lu, ahead_right, slot, g, lim).w, 0);
  // Within reverse_radius of the slot, a v < 0 demand stops the robot.
  Pose2 near{sp.x() + 0.02 - g.d, sp.y(), 0.0};
  ASSERT_LT(sbc_law(leader, lu, near, slot, g).v, 0);
  EXPECT_EQ(sbc_command(leader, lu, near, slot, g, lim), (Twist{0, 0}));
}

TEST(Sbc, ForwardTurnEventuallyReachesSlot) {
  // A follower placed ahead of its slot loops round on forward arcs and then
  // settles, without ever reversing.
  const SbcGains g;
  const DriveLimits lim;
  const Slot slot{0.15, kPi};
  Pose2 leader{0, 0, 0};
  const Twist lu{0.03, 0.0};
  Pose2 follower{0.1, 0.02, 0.0};
  for (int k = 0; k < 1200; ++k) {
    const Twist u = sbc_command(leader, lu, follower, slot, g, lim);
    ASSERT_GE(u.v, 0);
    follower = integrate_unicycle(follower, u, 0.05);
    leader = integrate_unicycle(leader, lu, 0.05);
  }
  const Slot m = measure(leader, follower, g.d);
  EXPECT_LT(std::abs(m.l - slot.l), 0.005);
  EXPECT_LT(std::abs(wrap_pi(m.psi - slot.psi)), 2.0 * kDeg);
}

// -------------------------------------------------------------- Frenet

// Distance from p to the path (geometric cross-track error).
double distance_to(const Polyline& path, const Vec2& p) {
  return (path.point(path.project(p)) - p).norm();
}

Polyline sampled_circle(double r, int n) {
  std::vector<Vec2> pts;
  for (int i = 0; i <= n; ++i) {
    const double a = -kPi / 2 + 2 * kPi * i / n;  // start at (0, -r) heading +x
    pts.emplace_back(r * std::cos(a), r * std::sin(a) + r);
  }
  return Polyline(pts);
}

TEST(Frenet, ErrorsInPathFrame) {
  PathFollower f(Polyline::straight({0, 0}, {0, 1}));  // heading +y
  const FrenetErrors e = f.errors({-0.02, 0.1, kPi / 2 + 0.2});
  EXPECT_NEAR(e.s1, 0.1, 1e-15);
  EXPECT_NEAR(e.y1, 0.02, 1e-15);  // left of the path is positive
  EXPECT_NEAR(e.theta_tilde, 0.2, 1e-15);
}

TEST(Frenet, OnPathNoCorrection) {
  PathFollower f(Polyline::straight({0, 0}, {1, 0}));
  const Twist u = f.step({0, 0, 0}, 0.08, 0.05);
  EXPECT_DOUBLE_EQ(u.v, 0.08);
  EXPECT_NEAR(u.w, 0, 1e-15);
  EXPECT_NEAR(f.s(), 0.004, 1e-15);  // the target moved by v dt
  EXPECT_NEAR(f.remaining(), 0.996, 1e-15);
}

TEST(Frenet, LeftOfPathTurnsRight) {
  PathFollower f(Polyline::straight({0, 0}, {1, 0}));
  EXPECT_LT(f.step({0, 0.03, 0}, 0.08, 0.05).w, 0);
  f.reset(0);
  EXPECT_GT(f.step({0, -0.03, 0}, 0.08, 0.05).w, 0);
}

TEST(Frenet, LyapunovFunctionNonIncreasing) {
  // V = (s1^2 + y1^2) / 2 + (theta~ - delta)^2 / (2 gamma) along a fine-step
  // closed loop on a circle (no saturation, tiny dt).
  const FrenetGains gains;
  PathFollower f(sampled_circle(0.5, 20000), gains);
  Pose2 p{0.01, -0.02, 0.3};
  auto lyapunov = [&](const FrenetErrors& e) {
    const double delta = -gains.theta_a * std::tanh(gains.k_delta * e.y1);
    const double z = e.theta_tilde - delta;
    return 0.5 * (e.s1 * e.s1 + e.y1 * e.y1) + z * z / (2 * gains.gamma);
  };
  double prev = lyapunov(f.errors(p));
  for (int k = 0; k < 5000; ++k) {
    const Twist u = f.step(p, 0.08, 0.001);
    p = integrate_unicycle(p, u, 0.001);
    const double now = lyapunov(f.errors(p));
    EXPECT_LE(now, prev + 1e-6) << k;
    prev = now;
  }
  EXPECT_LT(prev, 1e-4);
}

// Drives a unicycle along `path` at speed v with e-puck saturation and dt =
// 0.05 s; returns the largest distance to the path after `transient` seconds,
// and checks that the target reaches the end.
double follow(const Polyline& path, const Pose2& start, double v, double transient, double* final_s,
              Pose2* final_pose) {
  const DriveLimits lim;
  const double dt = 0.05;
  PathFollower f(path);
  Pose2 p = start;
  double worst = 0, prev_s = f.s();
  const int steps = static_cast<int>((path.length() / v + 20.0) / dt);
  for (int k = 0; k < steps && f.remaining() > 0; ++k) {
    const Twist u = saturate(f.step(p, v, dt), lim);
    EXPECT_TRUE(std::isfinite(u.v) && std::isfinite(u.w));
    p = integrate_unicycle(p, u, dt);
    EXPECT_GE(f.s(), prev_s);  // the target never moves back
    prev_s = f.s();
    if (k * dt >= transient) {
      worst = std::max(worst, distance_to(path, p.position()));
      worst = std::max(worst, std::abs(f.errors(p).y1));
    }
  }
  *final_s = f.s();
  *final_pose = p;
  return worst;
}

TEST(Frenet, ConvergesOnCircle) {
  const Polyline path = sampled_circle(0.5, 3000);  // ~1 mm segments
  double s_end = 0;
  Pose2 end;
  const double worst = follow(path, {0, -0.03, 0}, 0.08, 10.0, &s_end, &end);
  EXPECT_LT(worst, 0.005);
  EXPECT_DOUBLE_EQ(s_end, path.length());
  EXPECT_LT((end.position() - path.points().back()).norm(), 0.01);
}

// Two straight legs joined by a circular fillet of radius rf, sampled every
// ~1 mm: (0,0) -> east, fillet turning left by `turn`, then a straight leg.
Polyline filleted_corner(double leg1, double rf, double turn, double leg2) {
  std::vector<Vec2> pts;
  const double step = 0.001;
  const int n1 = static_cast<int>(std::lround(leg1 / step));
  for (int i = 0; i < n1; ++i) pts.emplace_back(leg1 * i / n1, 0);
  const Vec2 centre(leg1, rf);
  const int n = static_cast<int>(std::ceil(rf * turn / step));
  for (int i = 0; i <= n; ++i) {
    const double a = -kPi / 2 + turn * i / n;
    pts.push_back(centre + rf * Vec2(std::cos(a), std::sin(a)));
  }
  const Vec2 start = pts.back();
  const Vec2 dir(std::cos(turn), std::sin(turn));
  const int n2 = static_cast<int>(std::lround(leg2 / step));
  for (int i = 1; i <= n2; ++i) pts.push_back(start + (leg2 * i / n2) * dir);
  return Polyline(pts);
}

TEST(Frenet, ConvergesOnFilletedCorner) {
  const Polyline path = filleted_corner(0.6, 0.1, kPi / 2, 0.6);
  EXPECT_NEAR(path.curvature(0.6 + 0.05), 10.0, 0.05);
  double s_end = 0;
  Pose2 end;
  // Start 3 cm left of the path, heading along it.
  const double worst = follow(path, {0, 0.03, 0}, 0.08, 5.0, &s_end, &end);
  EXPECT_LT(worst, 0.005);
  EXPECT_DOUBLE_EQ(s_end, path.length());
  EXPECT_LT((end.position() - path.points().back()).norm(), 0.01);
}

TEST(Frenet, ConvergesOnFilletedCornerFromRightAndSharperTurn) {
  const Polyline path = filleted_corner(0.5, 0.06, 2.0, 0.5);
  double s_end = 0;
  Pose2 end;
  const double worst = follow(path, {0, -0.03, 0.2}, 0.08, 5.0, &s_end, &end);
  EXPECT_LT(worst, 0.005);
  EXPECT_DOUBLE_EQ(s_end, path.length());
}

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

// -------------------------------------------------------------- energy

TEST(Energy, PowerFormula) {
  const EnergyParams p;
  const double b = 0.0265;
  EXPECT_DOUBLE_EQ(power({0, 0}, b, p), p.p_idle);
  // Straight at 0.1 m/s: both wheels 0.1 -> 0.1 + 5 * 0.2 = 1.1 W.
  EXPECT_NEAR(power({0.1, 0}, b, p), 1.1, 1e-12);
  // Tightest forward turn: inner wheel 0, outer 2 v.
  EXPECT_NEAR(power({0.05, 0.05 / b}, b, p), 0.1 + 5 * 0.1, 1e-12);
  // Opposite wheels count by magnitude: 0.1 + 5 * (0.053 + 0.053).
  EXPECT_NEAR(power({0.0, 2.0}, b, p), 0.1 + 5 * 0.106, 1e-12);
  EnergyParams q;
  q.p_idle = 0.3;
  q.k_m = 2.0;
  EXPECT_NEAR(power({0.1, 1.0}, b, q), 0.3 + 2 * (0.0735 + 0.1265), 1e-12);
}

TEST(Energy, StoppedRobotDrawsIdleOverARun) {
  const EnergyParams p;
  double e = 0;
  for (int k = 0; k < 200; ++k) e += power({0, 0}, 0.0265, p) * 0.05;
  EXPECT_NEAR(e, p.p_idle * 10.0, 1e-12);
}

}  // namespace
}  // namespace shoal
