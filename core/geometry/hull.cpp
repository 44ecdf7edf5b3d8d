#include "geometry/hull.h"

#include <CGAL/Convex_hull_traits_adapter_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>

namespace shoal {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;
using IndexTraits =
    CGAL::Convex_hull_traits_adapter_2<Kernel, CGAL::Pointer_property_map<Point2>::type>;

Vec2 vertex_mean(const std::vector<Vec2>& pts) {
  Vec2 sum = Vec2::Zero();
  for (const Vec2& p : pts) sum += p;
  return sum / static_cast<double>(pts.size());
}
}  // namespace

std::vector<std::size_t> convex_hull_indices(const std::vector<Vec2>& points) {
  std::vector<std::size_t> out;
  if (points.empty()) return out;
  std::vector<Point2> cgal_points;
  cgal_points.reserve(points.size());
  for (const Vec2& p : points) cgal_points.emplace_back(p.x(), p.y());
  std::vector<std::size_t> indices(points.size());
  std::iota(indices.begin(), indices.end(), std::size_t{0});
  // Exact predicates: the CCW order and the dropping of collinear points are
  // decided exactly, so the result does not depend on round-off.
  CGAL::convex_hull_2(indices.begin(), indices.end(), std::back_inserter(out),
                      IndexTraits(CGAL::make_property_map(cgal_points)));
  return out;
}

Vec2 polygon_centroid(const std::vector<Vec2>& polygon) {
  if (polygon.empty()) return Vec2::Zero();
  // Shoelace formula relative to the first vertex (less cancellation).
  const Vec2& o = polygon.front();
  double twice_area = 0;
  Vec2 acc = Vec2::Zero();
  Vec2 lo = o, hi = o;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 a = polygon[i] - o;
    const Vec2 b = polygon[(i + 1) % polygon.size()] - o;
    const double cross = a.x() * b.y() - b.x() * a.y();
    twice_area += cross;
    acc += cross * (a + b);
    lo = lo.cwiseMin(polygon[i]);
    hi = hi.cwiseMax(polygon[i]);
  }
  // "Near zero": relative to the square of the bounding box's diagonal, so the
  // test is scale-free; one or two points or collinear ones fall here.
  const double diag2 = (hi - lo).squaredNorm();
  if (diag2 == 0 || std::abs(twice_area) <= 1e-12 * diag2) return vertex_mean(polygon);
  return o + acc / (3.0 * twice_area);
}

HullSummary summarize_hull(const std::vector<Vec2>& points) {
  HullSummary h;
  h.indices = convex_hull_indices(points);
  if (h.indices.empty()) return h;
  std::vector<Vec2> poly;
  poly.reserve(h.indices.size());
  for (std::size_t i : h.indices) poly.push_back(points[i]);
  h.centroid = polygon_centroid(poly);
  for (const Vec2& v : poly) h.radius = std::max(h.radius, (v - h.centroid).norm());
  return h;
}

}  // namespace shoal
