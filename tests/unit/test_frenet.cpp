// Unit tests of core/control/frenet: the path follower's errors in the path
// frame, its Lyapunov function, and convergence on circles and filleted
// corners (docs/method.md "The laws").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "control/drive.h"
#include "control/frenet.h"
#include "control/unicycle.h"
#include "geometry/angle.h"
#include "geometry/polyline.h"

namespace shoal {
namespace {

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

}  // namespace
}  // namespace shoal
