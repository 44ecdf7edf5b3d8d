#pragma once
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "geometry/pose.h"

namespace shoal {

/// A uniform grid over points, rebuilt each tick, for neighbour queries in
/// O(n) instead of O(n^2). Cells are `cell` metres square.
class SpatialGrid {
 public:
  SpatialGrid(const std::vector<Vec2>& points, double cell);
  /// Calls f(j) for every point j in the 3x3 cells around p (a superset of the
  /// points within `cell` of p), in increasing index order per cell.
  template <class F>
  void near(const Vec2& p, F&& f) const {
    const auto [cx, cy] = key_of(p);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        auto it = cells_.find(pack(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (std::size_t j : it->second) f(j);
      }
  }

 private:
  std::pair<std::int64_t, std::int64_t> key_of(const Vec2& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() / cell_)),
            static_cast<std::int64_t>(std::floor(p.y() / cell_))};
  }
  static std::uint64_t pack(std::int64_t x, std::int64_t y) {
    return (static_cast<std::uint64_t>(x) << 32) ^ (static_cast<std::uint64_t>(y) & 0xffffffffu);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

inline SpatialGrid::SpatialGrid(const std::vector<Vec2>& points, double cell) : cell_(cell) {
  cells_.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto [x, y] = key_of(points[i]);
    cells_[pack(x, y)].push_back(i);
  }
}

}  // namespace shoal
