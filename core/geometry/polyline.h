#pragma once
#include <vector>

#include "geometry/pose.h"

namespace shoal {

/// A path as a polyline parametrised by arc length s (m), s in [0, length()].
/// Heading and curvature are piecewise: heading is that of the segment holding
/// s; curvature is the turn between neighbouring segments divided by their mean
/// length, so a densely sampled arc of radius R reports 1/R.
class Polyline {
 public:
  /// Precondition: at least two points, consecutive points distinct.
  explicit Polyline(std::vector<Vec2> points);

  double length() const { return cum_.back(); }
  const std::vector<Vec2>& points() const { return pts_; }
  Vec2 point(double s) const;        ///< s clamped to [0, length()]
  double heading(double s) const;    ///< rad
  double curvature(double s) const;  ///< 1/m, signed, positive turning left
  /// Arc length of the point of the path nearest to p, searched in
  /// [s_from, s_from + window] (window < 0: the whole path).
  double project(const Vec2& p, double s_from = 0, double window = -1) const;

  /// A straight segment from a to b.
  static Polyline straight(const Vec2& a, const Vec2& b);
  /// Resamples every segment so that no piece is longer than step (m).
  Polyline resampled(double step) const;

 private:
  std::size_t segment(double s) const;
  /// Where s (clamped to [0, length()]) falls: its segment k and the share t
  /// in [0, 1] of that segment's length before it.
  struct Place {
    std::size_t k;
    double t;
  };
  Place place(double s) const;
  std::vector<Vec2> pts_;
  std::vector<double> cum_;    ///< cumulative arc length at each point
  std::vector<double> kappa_;  ///< curvature at each point
};

/// The index of the point of `points` nearest to p (the first of equals).
/// Precondition: points is not empty.
std::size_t nearest_index(const std::vector<Vec2>& points, const Vec2& p);

/// The distance from p to the segment from a to b (to a when a == b).
double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);

/// The length of the way through `points` in order (0 for fewer than two).
double way_length(const std::vector<Vec2>& points);
/// The way through `points` cut at arc length s (the whole way when longer).
std::vector<Vec2> way_until(const std::vector<Vec2>& points, double s);

}  // namespace shoal
