#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "geometry/pose.h"

namespace shoal {

/// A uniform grid over points, rebuilt each tick, for neighbour queries in
/// O(n) instead of O(n^2). Cells are `cell` metres square and keyed by
/// floor(x / cell), floor(y / cell); a query visits the 3x3 cells around a
/// point, so it sees a superset of the points within `cell` of it.
///
/// The cells are buckets of one flat array (a counting sort by cell), over the
/// points' bounding box, row by row: a query reads three runs of the array, and
/// a rebuild reuses the grid's buffers, so it allocates only when the swarm
/// outgrows every earlier one. A box with far more cells than points (a robot
/// far from the rest) is folded: cell keys are taken modulo the bucket counts,
/// so far cells share buckets; that only adds points to a query's superset.
class SpatialGrid {
 public:
  /// Files `points` (at most 2^32 - 1 of them) in cells `cell` metres square.
  void rebuild(const std::vector<Vec2>& points, double cell);

  /// Calls f(j) for every point j in the 3x3 cells around p, each once (a
  /// superset of the points within `cell` of p), in increasing index order per
  /// cell when the grid is not folded.
  template <class F>
  void near(const Vec2& p, F&& f) const {
    near_runs(p, [&](const std::uint32_t* first, const std::uint32_t* last) {
      for (; first != last; ++first) f(static_cast<std::size_t>(*first));
    });
  }

  /// The points near(p) visits, as runs of indices: f(first, last) per run.
  template <class F>
  void near_runs(const Vec2& p, F&& f) const {
    runs_around(key(p.x()) - x0_, key(p.y()) - y0_, f);
  }
  /// near_runs(points[i]) for the points of the last rebuild, without
  /// computing their cells again.
  template <class F>
  void near_runs_of(std::size_t i, F&& f) const {
    runs_around(kx_[i] - x0_, ky_[i] - y0_, f);
  }

 private:
  template <class F>
  void runs_around(std::int64_t cx, std::int64_t cy, F& f) const {
    const std::int64_t lo = std::max<std::int64_t>(cx - 1, 0), hi = std::min(cx + 1, span_x_);
    if (lo > hi) return;
    for (std::int64_t y = std::max<std::int64_t>(cy - 1, 0); y <= std::min(cy + 1, span_y_); ++y) {
      if (!folded_) {
        run(bucket(lo, y), bucket(hi, y) + 1, f);
        continue;
      }
      for (std::int64_t x = lo; x <= hi; ++x) run(bucket(x, y), bucket(x, y) + 1, f);
    }
  }

  // floor(v / cell), without a libm call: truncate, then step down below 0.
  std::int64_t key(double v) const {
    const double q = v / cell_;
    const auto t = static_cast<std::int64_t>(q);
    return t - (static_cast<double>(t) > q);
  }
  // Bucket of the cell (x, y), counted from the box's lowest corner.
  std::size_t bucket(std::int64_t x, std::int64_t y) const {
    if (folded_) {
      x %= w_;
      y %= h_;
    }
    return static_cast<std::size_t>(y * w_ + x);
  }
  // The points of buckets [b0, b1).
  template <class F>
  void run(std::size_t b0, std::size_t b1, F& f) const {
    f(order_.data() + start_[b0], order_.data() + start_[b1]);
  }
  void size_buckets(std::size_t n);

  double cell_ = 1;
  std::int64_t x0_ = 0, y0_ = 0;            ///< lowest cell key of the box
  std::int64_t span_x_ = -1, span_y_ = -1;  ///< highest cell key - lowest
  std::int64_t w_ = 0, h_ = 0;              ///< buckets per row, rows
  bool folded_ = false;
  std::vector<std::uint32_t> start_;   ///< bucket b holds order_[start_[b], start_[b + 1])
  std::vector<std::uint32_t> order_;   ///< point indices, bucket by bucket
  std::vector<std::uint32_t> filed_;   ///< each point's bucket
  std::vector<std::int64_t> kx_, ky_;  ///< each point's cell keys
};

inline void SpatialGrid::rebuild(const std::vector<Vec2>& points, double cell) {
  cell_ = cell;
  const std::size_t n = points.size();
  kx_.resize(n);
  ky_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    kx_[i] = key(points[i].x());
    ky_[i] = key(points[i].y());
  }
  x0_ = n == 0 ? 0 : *std::min_element(kx_.begin(), kx_.end());
  y0_ = n == 0 ? 0 : *std::min_element(ky_.begin(), ky_.end());
  span_x_ = n == 0 ? -1 : *std::max_element(kx_.begin(), kx_.end()) - x0_;
  span_y_ = n == 0 ? -1 : *std::max_element(ky_.begin(), ky_.end()) - y0_;
  size_buckets(n);
  filed_.resize(n);
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    filed_[i] = static_cast<std::uint32_t>(bucket(kx_[i] - x0_, ky_[i] - y0_));
    ++start_[filed_[i] + 1];
  }
  for (std::size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
  // Filed in index order, so each bucket lists its points in increasing index.
  for (std::size_t i = 0; i < n; ++i) order_[start_[filed_[i]]++] = static_cast<std::uint32_t>(i);
  // Filing advanced every start to the next bucket's: shift them back.
  for (std::size_t b = start_.size() - 1; b > 0; --b) start_[b] = start_[b - 1];
  start_[0] = 0;
}

// Buckets for the box, at most about 4 per point: beyond that the box is folded,
// keeping at least 3 buckets a side so a query's 3x3 cells fall in distinct ones.
inline void SpatialGrid::size_buckets(std::size_t n) {
  const auto cap = static_cast<std::int64_t>(4 * n + 64);
  const std::int64_t cols = span_x_ + 1, rows = span_y_ + 1;
  folded_ = cols > cap || rows > cap || cols * rows > cap;
  if (!folded_) {
    w_ = cols;
    h_ = rows;
  } else {
    const auto side = static_cast<std::int64_t>(std::sqrt(static_cast<double>(cap)));
    h_ = std::min(rows, std::max<std::int64_t>(3, side));
    w_ = std::min(cols, std::max<std::int64_t>(3, cap / h_));
  }
  start_.assign(static_cast<std::size_t>(w_ * h_) + 1, 0);
}

}  // namespace shoal
