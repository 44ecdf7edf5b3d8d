// Unit tests of core/geometry: Polyline (arc-length path) and the convex hull.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "geometry/angle.h"
#include "geometry/hull.h"
#include "geometry/polyline.h"

namespace shoal {
namespace {

// A circle of radius r about the origin, counter-clockwise from angle a0 over
// `sweep` rad, sampled with n segments.
std::vector<Vec2> arc_points(double r, double a0, double sweep, int n) {
  std::vector<Vec2> pts;
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + sweep * i / n;
    pts.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return pts;
}

TEST(Polyline, StraightSegmentLengthPointHeading) {
  const Polyline p = Polyline::straight({1, 1}, {4, 5});
  EXPECT_DOUBLE_EQ(p.length(), 5.0);
  EXPECT_NEAR((p.point(2.5) - Vec2(2.5, 3.0)).norm(), 0, 1e-12);
  EXPECT_NEAR(p.heading(1.0), std::atan2(4.0, 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(p.curvature(2.0), 0.0);
  // s is clamped to [0, length].
  EXPECT_NEAR((p.point(-1) - Vec2(1, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR((p.point(9) - Vec2(4, 5)).norm(), 0, 1e-12);
}

TEST(Polyline, LShapeLengthPointHeadingAtVertices) {
  const Polyline p({{0, 0}, {2, 0}, {2, 1}});
  EXPECT_DOUBLE_EQ(p.length(), 3.0);
  EXPECT_NEAR((p.point(1.0) - Vec2(1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((p.point(2.5) - Vec2(2, 0.5)).norm(), 0, 1e-12);
  EXPECT_NEAR(p.heading(0.5), 0.0, 1e-12);
  EXPECT_NEAR(p.heading(2.5), kPi / 2, 1e-12);
  EXPECT_NEAR(p.heading(3.0), kPi / 2, 1e-12);  // the end belongs to the last segment
  // The turn of pi/2 over a mean segment length of 1.5 m, positive (left).
  EXPECT_NEAR(p.curvature(2.0), (kPi / 2) / 1.5, 1e-12);
}

TEST(Polyline, SampledCircleCurvatureIsOneOverR) {
  const double r = 0.5;
  const Polyline p(arc_points(r, -kPi / 2, kPi, 500));
  EXPECT_NEAR(p.length(), kPi * r, 1e-5);  // chord polygon slightly short
  for (double s = 0; s <= p.length(); s += 0.05) EXPECT_NEAR(p.curvature(s), 1.0 / r, 1e-3) << s;
  // Heading at s is tangent to the circle, to within half a segment's turn.
  EXPECT_NEAR(wrap_pi(p.heading(p.length() / 2) - kPi / 2), 0, kPi / 500);
  // The same circle clockwise turns right: negative curvature.
  std::vector<Vec2> cw = arc_points(r, 0, kPi, 500);
  std::reverse(cw.begin(), cw.end());
  EXPECT_NEAR(Polyline(cw).curvature(0.7), -1.0 / r, 1e-3);
}

TEST(Polyline, ProjectFindsNearestArcLength) {
  const Polyline p({{0, 0}, {2, 0}, {2, 2}});
  EXPECT_NEAR(p.project({0.7, 0.3}), 0.7, 1e-12);
  EXPECT_NEAR(p.project({2.4, 1.5}), 3.5, 1e-12);
  EXPECT_NEAR(p.project({-1, -1}), 0.0, 1e-12);
  EXPECT_NEAR(p.project({5, 5}), 4.0, 1e-12);
  // A window restricts the search: the point nearest (1.9, 1.0) is on the
  // second leg, but searching [0, 1.5] only gives the end of the window.
  EXPECT_NEAR(p.project({1.9, 1.0}), 3.0, 1e-12);
  EXPECT_NEAR(p.project({1.9, 1.0}, 0.0, 1.5), 1.5, 1e-12);
  EXPECT_NEAR(p.project({0.2, 0.1}, 2.5, 10.0), 2.5, 1e-12);
  // On a sampled circle the projection of an outside point is its angle * R.
  const Polyline c(arc_points(1.0, 0, kPi, 1000));
  EXPECT_NEAR(c.project({0, 3}), kPi / 2, 1e-4);
}

TEST(Polyline, ResampledKeepsGeometry) {
  const Polyline p({{0, 0}, {1, 0}, {1, 0.35}});
  const Polyline q = p.resampled(0.1);
  EXPECT_NEAR(q.length(), p.length(), 1e-12);
  for (std::size_t i = 1; i < q.points().size(); ++i)
    EXPECT_LE((q.points()[i] - q.points()[i - 1]).norm(), 0.1 + 1e-12);
  EXPECT_EQ(q.points().size(), 10u + 4u + 1u);
  for (double s = 0; s <= p.length(); s += 0.07)
    EXPECT_NEAR((q.point(s) - p.point(s)).norm(), 0, 1e-12);
}

TEST(Polyline, RejectsDegenerateInput) {
  EXPECT_THROW(Polyline({{0, 0}}), std::invalid_argument);
  EXPECT_THROW(Polyline({{0, 0}, {1, 0}, {1, 0}}), std::invalid_argument);
}

// ---------------------------------------------------------------- hull

// Rotates indices so the hull starts at its smallest index, for comparison.
std::vector<std::size_t> canonical(std::vector<std::size_t> h) {
  std::rotate(h.begin(), std::min_element(h.begin(), h.end()), h.end());
  return h;
}

double signed_area(const std::vector<Vec2>& pts, const std::vector<std::size_t>& h) {
  double a = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Vec2& p = pts[h[i]];
    const Vec2& q = pts[h[(i + 1) % h.size()]];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

TEST(Hull, SquareWithInteriorPointsGivesCornersCounterClockwise) {
  const std::vector<Vec2> pts = {{0.5, 0.5}, {1, 1}, {0.2, 0.7}, {0, 1},  {0, 0},
                                 {0.5, 0},   {1, 0}, {0.9, 0.1}, {1, 0.5}};
  const auto h = convex_hull_indices(pts);
  // Corners (1,1)=1, (0,1)=3, (0,0)=4, (1,0)=6; edge midpoints are dropped.
  ASSERT_EQ(h.size(), 4u);
  EXPECT_EQ(canonical(h), (std::vector<std::size_t>{1, 3, 4, 6}));
  EXPECT_NEAR(signed_area(pts, h), 1.0, 1e-12);  // positive: counter-clockwise
}

TEST(Hull, CollinearPointsGiveTheTwoEnds) {
  const std::vector<Vec2> pts = {{1, 1}, {0, 0}, {3, 3}, {2, 2}};
  const auto h = convex_hull_indices(pts);
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(canonical(h), (std::vector<std::size_t>{1, 2}));
}

TEST(Hull, OneAndTwoPointsAndEmpty) {
  EXPECT_TRUE(convex_hull_indices({}).empty());
  EXPECT_EQ(convex_hull_indices({{3, 4}}), (std::vector<std::size_t>{0}));
  EXPECT_EQ(canonical(convex_hull_indices({{3, 4}, {1, 2}})), (std::vector<std::size_t>{0, 1}));
}

TEST(Hull, CentroidOfTriangleAndLShape) {
  const Vec2 c = polygon_centroid({{0, 0}, {3, 0}, {0, 3}});
  EXPECT_NEAR((c - Vec2(1, 1)).norm(), 0, 1e-12);
  // L-shape: a 2x1 bar plus a 1x1 square on top of its left end; area 3.
  // Centroid = (2 * (1, 0.5) + 1 * (0.5, 1.5)) / 3 = (5/6, 5/6).
  const Vec2 l = polygon_centroid({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  EXPECT_NEAR((l - Vec2(5.0 / 6.0, 5.0 / 6.0)).norm(), 0, 1e-12);
  // Not the vertex mean, which is (1, 1).
  EXPECT_GT((l - Vec2(1, 1)).norm(), 0.2);
  // Far from the origin, the result does not suffer from cancellation.
  const Vec2 far = polygon_centroid({{1e6, 1e6}, {1e6 + 3, 1e6}, {1e6, 1e6 + 3}});
  EXPECT_NEAR((far - Vec2(1e6 + 1, 1e6 + 1)).norm(), 0, 1e-6);
}

TEST(Hull, CentroidDegenerateIsVertexMean) {
  EXPECT_NEAR((polygon_centroid({{2, 3}}) - Vec2(2, 3)).norm(), 0, 1e-12);
  EXPECT_NEAR((polygon_centroid({{0, 0}, {4, 2}}) - Vec2(2, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR((polygon_centroid({{0, 0}, {1, 1}, {4, 4}}) - Vec2(5.0 / 3, 5.0 / 3)).norm(), 0,
              1e-12);
  EXPECT_NEAR(polygon_centroid({}).norm(), 0, 0);
}

TEST(Hull, SummarizeHull) {
  // A 2x2 square centred at (1, 1) plus interior points that must not count.
  const std::vector<Vec2> pts = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}, {1.5, 0.5}};
  const HullSummary h = summarize_hull(pts);
  EXPECT_EQ(canonical(h.indices), (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_NEAR((h.centroid - Vec2(1, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR(h.radius, std::sqrt(2.0), 1e-12);
  // Collinear troop: the midpoint of the ends, radius half the span.
  const HullSummary line = summarize_hull({{0, 0}, {1, 0}, {4, 0}});
  EXPECT_NEAR((line.centroid - Vec2(2, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR(line.radius, 2.0, 1e-12);
  // One robot: itself, radius 0.
  const HullSummary one = summarize_hull({{5, -1}});
  EXPECT_EQ(one.indices.size(), 1u);
  EXPECT_NEAR((one.centroid - Vec2(5, -1)).norm(), 0, 1e-12);
  EXPECT_DOUBLE_EQ(one.radius, 0.0);
}

}  // namespace
}  // namespace shoal
