#pragma once
#include <vector>

#include "geometry/pose.h"

namespace shoal {

/// Indices of the points on the convex hull, counter-clockwise, no collinear
/// points. CGAL does the work (in hull.cpp only, so its compile cost is paid once).
std::vector<std::size_t> convex_hull_indices(const std::vector<Vec2>& points);

/// Area centroid of a simple polygon given counter-clockwise; the vertex mean
/// when its area is (near) zero, as for one, two or collinear points.
Vec2 polygon_centroid(const std::vector<Vec2>& polygon);

/// The troop hull summary that GroupInfo carries: hull vertices, their centroid
/// and the largest centroid-to-vertex distance (m).
struct HullSummary {
  std::vector<std::size_t> indices;  ///< into the input points
  Vec2 centroid = Vec2::Zero();
  double radius = 0;
};
HullSummary summarize_hull(const std::vector<Vec2>& points);

}  // namespace shoal
