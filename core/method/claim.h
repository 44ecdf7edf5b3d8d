#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "model/robot_state.h"

namespace shoal {

/// The wire bounds (idl/shoal.idl: sequence<ClaimEntry, 24>, sequence<Point2, 8>).
inline constexpr std::size_t kMaxClaimEntries = 24;
inline constexpr std::size_t kMaxClaimVertices = 8;

/// A convex region of the plane: its vertices counter-clockwise (3 to
/// kMaxClaimVertices of them), every robot centre it is meant to hold inside.
/// Held in place, not on the heap: every GroupInfo carries up to 24 of them
/// and each robot's input book keeps a copy of every leader's.
class Region {
 public:
  Region() = default;
  Region(std::initializer_list<Vec2> points) {
    for (const Vec2& p : points) push_back(p);
  }
  std::size_t size() const { return n_; }
  bool empty() const { return n_ == 0; }
  /// A vertex past the bound is not kept, and marks the region as overflowed
  /// (no valid region: is_convex_region refuses it).
  void push_back(const Vec2& p) {
    if (n_ < kMaxClaimVertices)
      v_[n_++] = p;
    else
      overflowed_ = true;
  }
  void pop_back() { --n_; }
  bool overflowed() const { return overflowed_; }
  const Vec2& operator[](std::size_t i) const { return v_[i]; }
  Vec2& operator[](std::size_t i) { return v_[i]; }
  const Vec2& front() const { return v_[0]; }
  const Vec2& back() const { return v_[n_ - 1]; }
  const Vec2* begin() const { return v_.data(); }
  const Vec2* end() const { return v_.data() + n_; }
  Vec2* begin() { return v_.data(); }
  Vec2* end() { return v_.data() + n_; }
  bool operator==(const Region& o) const {
    return n_ == o.n_ && overflowed_ == o.overflowed_ && std::equal(begin(), end(), o.begin());
  }

 private:
  std::array<Vec2, kMaxClaimVertices> v_;
  std::uint8_t n_ = 0;
  bool overflowed_ = false;
};

/// One piece of a troop's claim: a region held over the ticks [from, to).
struct ClaimEntry {
  Tick from = 0, to = 0;
  Region region;
  bool operator==(const ClaimEntry&) const = default;
};

/// A troop's claim on space and time (docs/method.md "Claims"): where every
/// robot centre of the troop will be over the horizon, as time-stamped convex
/// regions. Two troops whose claims do not intersect cannot come closer than
/// the clearance the regions were inflated by.
struct Claim {
  std::vector<ClaimEntry> entries;  ///< at most kMaxClaimEntries
  bool operator==(const Claim&) const = default;
};

/// The smallest polygon with edges along the 8 directions k·π/4 that holds
/// every disc of radius `inflate` about `points` (an 8-DOP): convex,
/// counter-clockwise, 8 vertices (coincident ones merged, at least 3 kept
/// distinct while inflate > 0). Points must not be empty.
Region octagon_around(const std::vector<Vec2>& points, double inflate);

/// Whether `r` is a region as the wire may carry it: 3 to kMaxClaimVertices
/// finite vertices, counter-clockwise and convex (collinear edges allowed).
bool is_convex_region(const Region& r);

/// Whether two convex regions share a point (touching counts: a claim is a
/// closed set). Separating axis test over both polygons' edge normals.
bool regions_intersect(const Region& a, const Region& b);
/// Whether p lies in the convex region r (its boundary included).
bool region_contains(const Region& r, const Vec2& p);
/// How far p lies outside r (0 inside): the largest signed distance to an edge line.
double distance_outside(const Region& r, const Vec2& p);

/// Whether two entries overlap in time (half-open intervals) and in space.
bool entries_intersect(const ClaimEntry& a, const ClaimEntry& b);
/// Whether two claims conflict: some entry of one intersects some entry of the other.
bool claims_conflict(const Claim& a, const Claim& b);

/// The axis-aligned box round every region of a claim: most pairs of troops
/// are far apart, and a box test is four comparisons where two claims'
/// entries take a separating-axis test each.
struct ClaimBox {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  ClaimBox() = default;
  static ClaimBox everywhere() {
    ClaimBox b;
    b.x0 = b.y0 = -INFINITY;
    b.x1 = b.y1 = INFINITY;
    return b;
  }
  explicit ClaimBox(const Claim& c) {
    for (const ClaimEntry& e : c.entries)
      for (const Vec2& v : e.region) add(v);
  }
  void add(const Vec2& v) {
    x0 = std::min(x0, v.x()), y0 = std::min(y0, v.y());
    x1 = std::max(x1, v.x()), y1 = std::max(y1, v.y());
  }
  /// Whether the boxes come within `slack` (m) of each other.
  bool meets(const ClaimBox& o, double slack = 0) const {
    return x0 <= o.x1 + slack && o.x0 <= x1 + slack && y0 <= o.y1 + slack && o.y0 <= y1 + slack;
  }
};
/// m: boxes farther apart than this hold claims that claims_conflict never
/// finds in conflict, even in floating point. Regions a gap g apart are
/// separated along one of their edge normals by at least g cos(3 pi / 8)
/// (octagons: no corner turns more than 3 pi / 4), while the test's rounding
/// is about 1e-13 m at a few hundred metres from the origin; touching boxes
/// (slack 0) could hold regions that test finds to touch.
inline constexpr double kClaimBoxSlack = 1e-9;
/// Whether p lies in some entry of c that holds tick k.
bool claim_holds(const Claim& c, Tick k, const Vec2& p);
/// How far p lies outside every entry of c that holds tick k (0 when inside
/// one; +infinity when no entry holds k).
double claim_excursion(const Claim& c, Tick k, const Vec2& p);

}  // namespace shoal
