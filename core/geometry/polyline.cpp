#include "geometry/polyline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "geometry/angle.h"

namespace shoal {

Polyline::Polyline(std::vector<Vec2> points) : pts_(std::move(points)) {
  if (pts_.size() < 2) throw std::invalid_argument("Polyline: needs at least two points");
  cum_.assign(pts_.size(), 0.0);
  for (std::size_t i = 0; i < pts_.size(); ++i) {
    if (!std::isfinite(pts_[i].x()) || !std::isfinite(pts_[i].y()))
      throw std::invalid_argument("Polyline: non-finite point");
    if (i == 0) continue;
    const double len = (pts_[i] - pts_[i - 1]).norm();
    if (!(len > 0)) throw std::invalid_argument("Polyline: consecutive points coincide");
    cum_[i] = cum_[i - 1] + len;
  }
  // Curvature at each interior vertex: the turn between its two segments over
  // their mean length. The end points take their neighbour's value, so that a
  // sampled arc reports 1/R up to its ends; a single segment is straight.
  const std::size_t n = pts_.size();
  kappa_.assign(n, 0.0);
  auto seg_heading = [this](std::size_t k) {
    const Vec2 d = pts_[k + 1] - pts_[k];
    return std::atan2(d.y(), d.x());
  };
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double turn = wrap_pi(seg_heading(i) - seg_heading(i - 1));
    const double mean_len = 0.5 * (cum_[i + 1] - cum_[i - 1]);
    kappa_[i] = turn / mean_len;
  }
  if (n >= 3) {
    kappa_[0] = kappa_[1];
    kappa_[n - 1] = kappa_[n - 2];
  }
}

std::size_t Polyline::segment(double s) const {
  // The segment [cum_[k], cum_[k+1]) holding s; the last one holds the end.
  const auto it = std::upper_bound(cum_.begin(), cum_.end(), s);
  const auto k = static_cast<std::ptrdiff_t>(it - cum_.begin()) - 1;
  const auto last = static_cast<std::ptrdiff_t>(pts_.size()) - 2;
  return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(k, 0, last));
}

Polyline::Place Polyline::place(double s) const {
  s = std::clamp(s, 0.0, length());
  const std::size_t k = segment(s);
  const double len = cum_[k + 1] - cum_[k];
  return {k, std::clamp((s - cum_[k]) / len, 0.0, 1.0)};
}

Vec2 Polyline::point(double s) const {
  const auto [k, t] = place(s);
  return pts_[k] + t * (pts_[k + 1] - pts_[k]);
}

double Polyline::heading(double s) const {
  const std::size_t k = segment(std::clamp(s, 0.0, length()));
  const Vec2 d = pts_[k + 1] - pts_[k];
  return std::atan2(d.y(), d.x());
}

double Polyline::curvature(double s) const {
  // Linear between the vertex curvatures of the segment holding s.
  const auto [k, t] = place(s);
  return kappa_[k] + t * (kappa_[k + 1] - kappa_[k]);
}

double Polyline::project(const Vec2& p, double s_from, double window) const {
  const double lo = std::clamp(s_from, 0.0, length());
  const double hi = window < 0 ? length() : std::clamp(lo + window, lo, length());
  const std::size_t k0 = segment(lo);
  const std::size_t k1 = segment(hi);
  double best_s = lo;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t k = k0; k <= k1; ++k) {
    const Vec2 a = pts_[k];
    const Vec2 ab = pts_[k + 1] - a;
    const double len = cum_[k + 1] - cum_[k];
    double s = cum_[k] + std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) * len;
    s = std::clamp(s, lo, hi);
    const double d2 = (point(s) - p).squaredNorm();
    if (d2 < best_d2) {  // strict: ties keep the smallest s
      best_d2 = d2;
      best_s = s;
    }
  }
  return best_s;
}

Polyline Polyline::straight(const Vec2& a, const Vec2& b) {
  return Polyline({a, b});
}

Polyline Polyline::resampled(double step) const {
  if (!(step > 0)) throw std::invalid_argument("Polyline::resampled: step must be > 0");
  std::vector<Vec2> out;
  out.push_back(pts_.front());
  for (std::size_t k = 0; k + 1 < pts_.size(); ++k) {
    const double len = cum_[k + 1] - cum_[k];
    const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil(len / step)));
    for (std::size_t j = 1; j < pieces; ++j) {
      const double t = static_cast<double>(j) / static_cast<double>(pieces);
      out.push_back(pts_[k] + t * (pts_[k + 1] - pts_[k]));
    }
    out.push_back(pts_[k + 1]);
  }
  return Polyline(std::move(out));
}

std::size_t nearest_index(const std::vector<Vec2>& points, const Vec2& p) {
  std::size_t near = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
    if ((points[i] - p).squaredNorm() < (points[near] - p).squaredNorm()) near = i;
  return near;
}

double way_length(const std::vector<Vec2>& points) {
  double l = 0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) l += (points[i + 1] - points[i]).norm();
  return l;
}

std::vector<Vec2> way_until(const std::vector<Vec2>& points, double s) {
  std::vector<Vec2> out;
  if (points.empty()) return out;
  out.push_back(points.front());
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double len = (points[i + 1] - points[i]).norm();
    if (s <= len) {
      if (len > 0 && s > 0) out.push_back(points[i] + (points[i + 1] - points[i]) * (s / len));
      return out;
    }
    s -= len;
    out.push_back(points[i + 1]);
  }
  return out;
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace shoal
