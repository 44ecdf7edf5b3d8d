// Unit tests of core/method/lorenz: the first Lorenz lobe, sigma(alpha), the
// meeting-angle sectors and the scaled, trimmed bypass (docs/method.md "Lorenz bypass").
//
// Measured for the head-on "3+4" case below (BypassHeadOn.ThreePlusFour:
// sigma = 30, w_P = 0.15, clearance 0.124, kappa_max = 0.8 / 0.0265; the
// 3-robot subgroup leads from (0, 0.05) with offsets (-0.12, +-0.12), side +1;
// the 4-robot one from (0, -0.05) with (-0.12, +-0.12), (-0.24, 0), side -1):
// k = 0.01557 m per unit on both sides (their innermost robots stand equally
// far across the line), samples 36..316 of 325, a lobe 0.344 m wide (across
// f) and 0.426 m long (along f), 0.555 m of arc, heading 30 deg off f at the
// start, 60 deg at 95 % of the arc and 84 deg at the apogee, discrete
// curvature <= 27.4 1/m (the raw curvature / k <= 29.7 1/m over the samples).
// The prototype reported 0.27 m x 0.34 m, 64-79 deg and <= 30 1/m: this lobe
// is wider because the innermost follower starts 0.07 m across P's line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>
#include <vector>

#include "epuck.h"
#include "geometry/angle.h"
#include "geometry/polyline.h"
#include "method/lorenz.h"

namespace shoal {
namespace {

constexpr double kKappaMax = 0.8 / test::kHalfAxle;

double rho(const Vec2& p) {
  return p.norm();
}

/// Discrete curvature of a sampled curve at interior sample i: the turn
/// between its two segments over their mean length (unsigned).
double discrete_curvature(const std::vector<Vec2>& pts, std::size_t i) {
  const Vec2 a = pts[i] - pts[i - 1], b = pts[i + 1] - pts[i];
  const double turn = wrap_pi(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()));
  return std::abs(turn) / (0.5 * (a.norm() + b.norm()));
}

void expect_within_percent(const Vec2& got, const Vec2& want, double pct) {
  EXPECT_LE(std::abs(got.x() - want.x()), pct / 100 * std::abs(want.x())) << got.transpose();
  EXPECT_LE(std::abs(got.y() - want.y()), pct / 100 * std::abs(want.y())) << got.transpose();
}

BypassRequest head_on_three() {
  BypassRequest r;
  r.origin = {0, 0.05};
  r.forward = {1, 0};
  r.side = +1;
  r.sigma = 30;
  r.corridor_point = {0, 0};
  r.corridor_half_width = 0.15;
  r.subgroup_offsets = {{-0.12, 0.12}, {-0.12, -0.12}};
  return r;
}

BypassRequest head_on_four() {
  BypassRequest r = head_on_three();
  r.origin = {0, -0.05};
  r.side = -1;
  r.subgroup_offsets = {{-0.12, 0.12}, {-0.12, -0.12}, {-0.24, 0}};
  return r;
}

/// Every robot of the subgroup at the apogee, signed toward the request's side.
std::vector<double> subgroup_lateral(const BypassRequest& r, const Bypass& b) {
  const Vec2 n(-r.forward.y(), r.forward.x());
  const Vec2 toward = static_cast<double>(r.side) * n;
  std::vector<double> out{toward.dot(b.apogee - r.corridor_point)};
  for (const Vec2& off : r.subgroup_offsets)
    out.push_back(toward.dot(b.apogee + off - r.corridor_point));
  return out;
}

/// The largest |curvature| a follower of the path sees (vertices and 1 mm steps).
double polyline_max_curvature(const Polyline& p) {
  double m = 0;
  for (double s = 0; s <= p.length(); s += 0.001) m = std::max(m, std::abs(p.curvature(s)));
  return std::max(m, std::abs(p.curvature(p.length())));
}

// ---------------------------------------------------------------- Lorenz lobe

TEST(Lorenz, ApogeesMatchMeasuredWithinOnePercent) {
  expect_within_percent(lorenz_to_first_apogee(0.5).back(), {5.51, 26.91}, 1.0);
  expect_within_percent(lorenz_to_first_apogee(10).back(), {17.81, 27.43}, 1.0);
  expect_within_percent(lorenz_to_first_apogee(30).back(), {23.50, 27.44}, 1.0);
}

TEST(Lorenz, StartsAtInitialStateAndEndsAtFirstMaximumOfRho) {
  for (double sigma : {0.5, 1.0, 10.0, 30.0}) {
    const std::vector<Vec2> s = lorenz_to_first_apogee(sigma);
    ASSERT_GE(s.size(), 3u);
    EXPECT_EQ(s.front(), Vec2(0.2, 0.2));
    EXPECT_GT(rho(s.back()), 1.0);
    EXPECT_GE(rho(s.back()), rho(s[s.size() - 2]));
    // No earlier local maximum above 1: rho rises monotonically once above 1.
    for (std::size_t i = 1; i < s.size(); ++i) {
      if (rho(s[i - 1]) > 1.0) {
        EXPECT_GE(rho(s[i]), rho(s[i - 1])) << "sigma " << sigma << " i " << i;
      }
    }
  }
}

TEST(Lorenz, DeterministicAndThreadSafe) {
  // Several threads ask for the same, not yet computed sigmas at once.
  const std::vector<double> sigmas{17.25, 17.5, 17.75};
  std::vector<std::vector<std::vector<Vec2>>> got(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < got.size(); ++t)
    threads.emplace_back([&got, &sigmas, t] {
      for (double s : sigmas) got[t].push_back(lorenz_to_first_apogee(s));
    });
  for (auto& th : threads) th.join();
  for (std::size_t i = 0; i < sigmas.size(); ++i) {
    const std::vector<Vec2> ref = lorenz_to_first_apogee(sigmas[i]);
    for (const auto& g : got) EXPECT_EQ(g[i], ref);
  }
}

TEST(Lorenz, RejectsNonPositiveSigma) {
  EXPECT_THROW(lorenz_to_first_apogee(0.0), std::invalid_argument);
  EXPECT_THROW(lorenz_to_first_apogee(-1.0), std::invalid_argument);
}

// ---------------------------------------------------------------- sigma, sectors

TEST(Sigma, OfAlpha) {
  EXPECT_DOUBLE_EQ(sigma_of_alpha(0), 1.0);
  EXPECT_NEAR(sigma_of_alpha(kPi / 2), 15.5, 1e-12);
  EXPECT_DOUBLE_EQ(sigma_of_alpha(kPi), 30.0);
  EXPECT_NEAR(sigma_of_alpha(5 * kPi / 4), 1 + 29 * (1 - std::cos(5 * kPi / 4)) / 2, 1e-12);
  EXPECT_NEAR(sigma_of_alpha(5 * kPi / 4), 25.7530483, 1e-6);
  EXPECT_DOUBLE_EQ(sigma_of_alpha(kPi, 2.0, 10.0), 10.0);
}

TEST(Sector, InteriorsAndBoundaries) {
  const double d = kPi / 8;
  const double q1 = kPi / 2, q3 = 3 * kPi / 2;
  const auto below = [](double a) { return std::nextafter(a, -1.0); };
  const auto above = [](double a) { return std::nextafter(a, 10.0); };
  EXPECT_EQ(sector_of(kPi), Sector::frontal);
  EXPECT_EQ(sector_of(5 * kPi / 4), Sector::frontal);
  EXPECT_EQ(sector_of(0), Sector::same_direction);
  EXPECT_EQ(sector_of(7 * kPi / 4), Sector::same_direction);
  EXPECT_EQ(sector_of(q1), Sector::crossing);
  EXPECT_EQ(sector_of(q3), Sector::crossing);
  // frontal [q1 + d, q3 - d], closed at both ends.
  EXPECT_EQ(sector_of(q1 + d), Sector::frontal);
  EXPECT_EQ(sector_of(below(q1 + d)), Sector::crossing);
  EXPECT_EQ(sector_of(q3 - d), Sector::frontal);
  EXPECT_EQ(sector_of(above(q3 - d)), Sector::crossing);
  // crossing [q1 - d, q1 + d) and (q3 - d, q3 + d].
  EXPECT_EQ(sector_of(q1 - d), Sector::crossing);
  EXPECT_EQ(sector_of(below(q1 - d)), Sector::same_direction);
  EXPECT_EQ(sector_of(q3 + d), Sector::crossing);
  EXPECT_EQ(sector_of(above(q3 + d)), Sector::same_direction);
  // Angles outside [0, 2 pi) are wrapped; a custom delta moves the edges.
  EXPECT_EQ(sector_of(-kPi / 2), Sector::crossing);
  EXPECT_EQ(sector_of(kPi + 2 * kPi), Sector::frontal);
  EXPECT_EQ(sector_of(q1 + 0.2, 0.1), Sector::frontal);
  EXPECT_EQ(sector_of(q1 + 0.2, 0.3), Sector::crossing);
  EXPECT_STREQ(to_string(Sector::frontal), "frontal");
  EXPECT_STREQ(to_string(Sector::crossing), "crossing");
  EXPECT_STREQ(to_string(Sector::same_direction), "same_direction");
}

// ---------------------------------------------------------------- bypass

TEST(Bypass, HeadOnClearsTheWholeSubgroupAtTheApogee) {
  for (const BypassRequest& r : {head_on_three(), head_on_four()}) {
    const Bypass b = plan_bypass(r);
    ASSERT_TRUE(b.feasible);
    EXPECT_GE(b.k, r.k_min);
    EXPECT_LE(b.k, r.k_max);
    EXPECT_GE(b.lateral_clearance, r.clearance);
    EXPECT_LT(b.lateral_clearance, r.clearance + 0.005);  // the smallest k, not a big lobe
    for (double lat : subgroup_lateral(r, b))
      EXPECT_GE(lat, r.corridor_half_width + r.clearance) << "side " << r.side;
    ASSERT_GE(b.points.size(), 3u);
    EXPECT_EQ(b.points.front(), r.origin);
    EXPECT_EQ(b.points.back(), b.apogee);
    EXPECT_NO_THROW((void)b.path());
  }
}

TEST(Bypass, SkipsTheTightStartAndStaysFollowable) {
  const BypassRequest r = head_on_three();
  const Bypass b = plan_bypass(r);
  const std::vector<Vec2> raw = lorenz_to_first_apogee(r.sigma);
  ASSERT_GT(b.i_start, 1u);
  ASSERT_LT(b.i_end, raw.size() - 1);  // the apogee's tight end is trimmed too
  ASSERT_LT(b.i_start, b.i_end);
  // Every skipped sample at the start is too tight once scaled...
  for (std::size_t i = 1; i < b.i_start; ++i)
    EXPECT_GT(discrete_curvature(raw, i) / b.k, kKappaMax) << "i " << i;
  // ...and so is the first one beyond the end.
  EXPECT_GT(discrete_curvature(raw, b.i_end + 1) / b.k, kKappaMax);
  // Inside, the scaled raw curvature is followable (up to discretisation).
  for (std::size_t i = b.i_start + 1; i < b.i_end; ++i)
    EXPECT_LE(discrete_curvature(raw, i) / b.k, kKappaMax * 1.005) << "i " << i;
  // The path a follower sees.
  EXPECT_LE(b.max_curvature(), kKappaMax);
  EXPECT_LE(polyline_max_curvature(b.path()), kKappaMax);
  EXPECT_GT(b.max_curvature(), 0.5 * kKappaMax);  // it does use the turn it may
}

TEST(Bypass, CurvatureBoundHoldsAcrossSigmas) {
  for (double sigma : {1.0, 5.0, 10.0, 20.0, 30.0}) {
    BypassRequest r = head_on_three();
    r.sigma = sigma;
    const Bypass b = plan_bypass(r);
    EXPECT_LE(b.max_curvature(), kKappaMax) << "sigma " << sigma;
    EXPECT_LE(polyline_max_curvature(b.path()), kKappaMax) << "sigma " << sigma;
    if (b.feasible) {
      for (double lat : subgroup_lateral(r, b)) {
        EXPECT_GE(lat, r.corridor_half_width + r.clearance) << "sigma " << sigma;
      }
    }
  }
}

TEST(Bypass, SubgroupAlreadyClearGetsKMin) {
  BypassRequest r = head_on_three();
  r.origin = {0, 1.0};
  const Bypass b = plan_bypass(r);
  EXPECT_TRUE(b.feasible);
  EXPECT_EQ(b.k, r.k_min);
  EXPECT_GE(b.lateral_clearance, r.clearance);
}

TEST(Bypass, InfeasibleReturnsTheKMaxPlan) {
  BypassRequest r = head_on_three();
  r.corridor_half_width = 3.0;
  const Bypass b = plan_bypass(r);
  EXPECT_FALSE(b.feasible);
  EXPECT_EQ(b.k, r.k_max);
  EXPECT_LT(b.lateral_clearance, r.clearance);
  ASSERT_GE(b.points.size(), 2u);
  EXPECT_LE(b.max_curvature(), kKappaMax);
}

TEST(Bypass, MirrorRequestGivesTheReflectedPath) {
  const BypassRequest r = head_on_three();
  BypassRequest m = r;
  m.origin = {r.origin.x(), -r.origin.y()};
  m.side = -1;
  for (Vec2& off : m.subgroup_offsets) off.y() = -off.y();
  const Bypass a = plan_bypass(r), b = plan_bypass(m);
  EXPECT_EQ(a.k, b.k);
  EXPECT_EQ(a.i_start, b.i_start);
  EXPECT_EQ(a.i_end, b.i_end);
  EXPECT_EQ(a.lateral_clearance, b.lateral_clearance);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].x(), b.points[i].x()) << i;
    EXPECT_EQ(a.points[i].y(), -b.points[i].y()) << i;
  }
}

TEST(Bypass, RotatingTheRequestRotatesThePath) {
  const BypassRequest r = head_on_three();
  const double a = 2.0;  // rad
  BypassRequest q = r;
  q.forward = rotate(r.forward, a);
  q.origin = rotate(r.origin, a);
  q.corridor_point = rotate(r.corridor_point, a);
  for (Vec2& off : q.subgroup_offsets) off = rotate(off, a);
  const Bypass b0 = plan_bypass(r), b1 = plan_bypass(q);
  EXPECT_NEAR(b0.k, b1.k, 1e-9);
  ASSERT_EQ(b0.points.size(), b1.points.size());
  for (std::size_t i = 0; i < b0.points.size(); ++i)
    EXPECT_NEAR((rotate(b0.points[i], a) - b1.points[i]).norm(), 0, 1e-9) << i;
}

TEST(Bypass, RebuildGivesTheSameBits) {
  for (double sigma : {1.0, 10.0, 25.75, 30.0}) {
    for (const BypassRequest& base : {head_on_three(), head_on_four()}) {
      BypassRequest r = base;
      r.sigma = sigma;
      r.forward = Vec2(0.6, -0.8);
      const Bypass p = plan_bypass(r);
      const Bypass q =
          rebuild_bypass(r.origin, r.forward, r.side, r.sigma, p.k, p.i_start, p.i_end);
      EXPECT_EQ(q.k, p.k);
      EXPECT_EQ(q.i_start, p.i_start);
      EXPECT_EQ(q.i_end, p.i_end);
      EXPECT_EQ(q.points, p.points) << "sigma " << sigma;
      EXPECT_EQ(q.apogee, p.apogee);
      EXPECT_EQ(q.length(), p.length());
      EXPECT_EQ(q.max_curvature(), p.max_curvature());
    }
  }
}

TEST(Bypass, DeterministicAcrossThreads) {
  const BypassRequest r = head_on_four();
  const Bypass ref = plan_bypass(r);
  std::vector<Bypass> got(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < got.size(); ++t)
    threads.emplace_back([&got, &r, t] { got[t] = plan_bypass(r); });
  for (auto& th : threads) th.join();
  for (const Bypass& g : got) {
    EXPECT_EQ(g.k, ref.k);
    EXPECT_EQ(g.points, ref.points);
  }
}

TEST(Bypass, RejectsBadRequests) {
  BypassRequest r = head_on_three();
  r.k_min = 0;
  EXPECT_THROW((void)plan_bypass(r), std::invalid_argument);
  r = head_on_three();
  r.forward = Vec2::Zero();
  EXPECT_THROW((void)plan_bypass(r), std::invalid_argument);
  r = head_on_three();
  r.sigma = 0;
  EXPECT_THROW((void)plan_bypass(r), std::invalid_argument);
}

TEST(Bypass, LengthIsTheArcOfThePoints) {
  const Bypass b = plan_bypass(head_on_three());
  EXPECT_NEAR(b.length(), b.path().length(), 1e-12);
}

TEST(BypassHeadOn, ThreePlusFour) {
  // The figures recorded at the top of this file.
  for (const BypassRequest& r : {head_on_three(), head_on_four()}) {
    const Bypass b = plan_bypass(r);
    ASSERT_TRUE(b.feasible);
    const Vec2 f = r.forward, n(-f.y(), f.x());
    double wmin = 0, wmax = 0, lmin = 0, lmax = 0;
    for (const Vec2& p : b.points) {
      const double along = f.dot(p - r.origin), across = r.side * n.dot(p - r.origin);
      wmin = std::min(wmin, across);
      wmax = std::max(wmax, across);
      lmin = std::min(lmin, along);
      lmax = std::max(lmax, along);
    }
    const Polyline path = b.path();
    const double hf = std::atan2(f.y(), f.x());
    const auto off_f = [&](double s) {
      return std::abs(wrap_pi(path.heading(s) - hf)) * 180 / kPi;
    };
    std::printf(
        "[ lobe     ] side %+d k %.5f samples %zu..%zu width %.3f m length %.3f m arc %.3f m "
        "heading off f %.0f/%.0f/%.0f deg (start/95%%/apogee) kappa <= %.1f 1/m\n",
        r.side, b.k, b.i_start, b.i_end, wmax - wmin, lmax - lmin, b.length(), off_f(0),
        off_f(0.95 * path.length()), off_f(path.length()), b.max_curvature());
    EXPECT_LT(wmax - wmin, 0.40);
    EXPECT_LT(lmax - lmin, 0.50);
    EXPECT_LE(b.max_curvature(), kKappaMax);
    EXPECT_GT(off_f(path.length()), 60.0);
    EXPECT_LT(off_f(path.length()), 95.0);
  }
}

}  // namespace
}  // namespace shoal
