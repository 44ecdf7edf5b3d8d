#include "method/claim.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace shoal {
namespace {

// The 8 directions k·pi/4, exact to the last bit on every machine.
const double kS = std::sqrt(0.5);
const std::array<Vec2, 8> kDirections = {Vec2{1, 0},  Vec2{kS, kS},   Vec2{0, 1},  Vec2{-kS, kS},
                                         Vec2{-1, 0}, Vec2{-kS, -kS}, Vec2{0, -1}, Vec2{kS, -kS}};

// Outward normal of the edge a -> b of a counter-clockwise polygon (not unit).
Vec2 outward(const Vec2& a, const Vec2& b) {
  return {b.y() - a.y(), a.x() - b.x()};
}

// Whether an edge normal of `a` separates `b` from `a`.
bool separated_by_edges_of(const Region& a, const Region& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec2& v = a[i];
    const Vec2 n = outward(v, a[(i + 1) % a.size()]);
    if (n.squaredNorm() == 0) continue;
    double lowest = std::numeric_limits<double>::infinity();
    for (const Vec2& q : b) lowest = std::min(lowest, n.dot(q - v));
    if (lowest > 0) return true;
  }
  return false;
}

}  // namespace

Region octagon_around(const std::vector<Vec2>& points, double inflate) {
  std::array<double, 8> h;
  for (std::size_t k = 0; k < 8; ++k) {
    h[k] = -std::numeric_limits<double>::infinity();
    for (const Vec2& p : points) h[k] = std::max(h[k], p.dot(kDirections[k]));
    h[k] += inflate;
  }
  // Vertex k lies on the lines of directions k and k + 1 (Cramer's rule; the
  // determinant of two directions pi/4 apart is sin(pi/4)).
  Region r;
  for (std::size_t k = 0; k < 8; ++k) {
    const Vec2& a = kDirections[k];
    const Vec2& b = kDirections[(k + 1) % 8];
    const std::size_t j = (k + 1) % 8;
    const Vec2 v{(h[k] * b.y() - h[j] * a.y()) / kS, (a.x() * h[j] - b.x() * h[k]) / kS};
    if (r.empty() || (v - r.back()).norm() > 1e-12) r.push_back(v);
  }
  while (r.size() > 1 && (r.front() - r.back()).norm() <= 1e-12) r.pop_back();
  return r;
}

bool is_convex_region(const Region& r) {
  if (r.overflowed() || r.size() < 3 || r.size() > kMaxClaimVertices) return false;
  for (const Vec2& v : r)
    if (!std::isfinite(v.x()) || !std::isfinite(v.y())) return false;
  double area2 = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Vec2& a = r[i];
    const Vec2& b = r[(i + 1) % r.size()];
    area2 += cross(a, b);
    // Every other vertex on the edge's left: convex, counter-clockwise, and
    // wound once (a pentagram turns left at every vertex too).
    const double scale = std::max(1.0, (b - a).norm());
    for (const Vec2& q : r)
      if (cross(b - a, q - a) < -1e-9 * scale) return false;
  }
  return area2 > 0;
}

bool regions_intersect(const Region& a, const Region& b) {
  if (a.empty() || b.empty()) return false;
  return !separated_by_edges_of(a, b) && !separated_by_edges_of(b, a);
}

double distance_outside(const Region& r, const Vec2& p) {
  double out = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Vec2 n = outward(r[i], r[(i + 1) % r.size()]);
    const double len = n.norm();
    if (len == 0) continue;
    out = std::max(out, n.dot(p - r[i]) / len);
  }
  return std::max(out, 0.0);
}

bool region_contains(const Region& r, const Vec2& p) {
  if (r.size() < 3) return false;
  for (std::size_t i = 0; i < r.size(); ++i)
    if (outward(r[i], r[(i + 1) % r.size()]).dot(p - r[i]) > 0) return false;
  return true;
}

bool entries_intersect(const ClaimEntry& a, const ClaimEntry& b) {
  return a.from < b.to && b.from < a.to && regions_intersect(a.region, b.region);
}

bool claims_conflict(const Claim& a, const Claim& b) {
  for (const ClaimEntry& x : a.entries)
    for (const ClaimEntry& y : b.entries)
      if (entries_intersect(x, y)) return true;
  return false;
}

bool claim_holds(const Claim& c, Tick k, const Vec2& p) {
  return claim_excursion(c, k, p) == 0;
}

double claim_excursion(const Claim& c, Tick k, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const ClaimEntry& e : c.entries) {
    if (k < e.from || k >= e.to || e.region.size() < 3) continue;
    if (region_contains(e.region, p)) return 0;
    best = std::min(best, distance_outside(e.region, p));
  }
  return best;
}

}  // namespace shoal
