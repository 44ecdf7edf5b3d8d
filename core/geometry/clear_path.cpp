#include "geometry/clear_path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace shoal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// m of rounding a centre's distance to the plan's box is allowed: far more
// than a distance's rounding error, far less than a cell.
constexpr double kBoxTolerance = 1e-6;

// The standing robots with the distance each one must be kept at, nearest
// the plan's box first. Every point the plan asks about lies in that box (the
// grid's cells and what lies between them), so a centre's distance to the box
// bounds its distance to any of them: the scans below stop at the first
// centre from which on none can change the answer. A plan across one troop
// among many standing troops asks a few centres for every cell it opens
// instead of all. Minimum and maximum do not depend on the order of their
// terms, so the answers are those of a scan over every centre.
struct Field {
  std::vector<Vec2> centres;
  std::vector<double> hard;
  double soft = 0;
  std::vector<double> reach;  ///< each centre's distance to the box, less the tolerance
  std::vector<double> floor;  ///< no centre from i on has an excess below floor[i] in the box

  Field(const std::vector<Vec2>& standing, std::vector<double> hard_of, double soft_distance,
        const Vec2& lo, const Vec2& hi)
      : soft(soft_distance) {
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = 0; i < standing.size(); ++i) {
      const Vec2& c = standing[i];
      const Vec2 out(std::max({0.0, lo.x() - c.x(), c.x() - hi.x()}),
                     std::max({0.0, lo.y() - c.y(), c.y() - hi.y()}));
      order.push_back({out.norm() - kBoxTolerance, i});
    }
    std::sort(order.begin(), order.end());
    for (const auto& [d, i] : order) {
      centres.push_back(standing[i]);
      hard.push_back(hard_of[i]);
      reach.push_back(d);
      floor.push_back(d - hard_of[i]);
    }
    for (std::size_t i = floor.size(); i-- > 1;) floor[i - 1] = std::min(floor[i - 1], floor[i]);
  }

  // How much farther than its own hard distance the nearest centre is.
  double excess(const Vec2& q) const {
    double e = kInf;
    for (std::size_t i = 0; i < centres.size() && floor[i] < e; ++i)
      e = std::min(e, (q - centres[i]).norm() - hard[i]);
    return e;
  }
  // excess(q) >= 0.
  bool clear(const Vec2& q) const {
    for (std::size_t i = 0; i < centres.size() && floor[i] < 0; ++i)
      if ((q - centres[i]).norm() - hard[i] < 0) return false;
    return true;
  }
  // 0 beyond the soft distance of every centre, 1 at a hard distance.
  double crowding(const Vec2& q) const {
    double c = 0;
    for (std::size_t i = 0; i < centres.size() && reach[i] < soft; ++i) {
      const double span = soft - hard[i];
      if (span <= 0) continue;
      c = std::max(c, std::clamp((soft - (q - centres[i]).norm()) / span, 0.0, 1.0));
    }
    return c;
  }
  // The smallest excess along a segment.
  double segment_excess(const Vec2& a, const Vec2& b, double step) const {
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    double e = kInf;
    for (int k = 0; k <= n; ++k) e = std::min(e, excess(a + (b - a) * (double(k) / n)));
    return e;
  }
  double path_excess(const std::vector<Vec2>& pts, double step) const {
    double e = kInf;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
      e = std::min(e, segment_excess(pts[i], pts[i + 1], step));
    return e;
  }
};

// The box every point a plan asks about lies in: the grid's (astar), one
// cell wider for its last row and column.
std::pair<Vec2, Vec2> plan_box(const Vec2& start, const Vec2& goal, const ClearPathParams& p) {
  const Vec2 lo = start.cwiseMin(goal) - Vec2::Constant(p.margin + p.cell);
  const Vec2 hi = start.cwiseMax(goal) + Vec2::Constant(p.margin + 2 * p.cell);
  return {lo, hi};
}

// A* pops the cheapest entry first, ties to the lower cell index.
struct Open {
  double key;
  std::size_t cell;
};
bool before(const Open& a, const Open& b) {
  return a.key < b.key || (!(b.key < a.key) && a.cell < b.cell);
}

// A*'s open cells, one entry each, keyed by cost plus heuristic: a cell
// whose cost falls has its key lowered in place. A heap that took a new entry
// for every improvement (and skipped the stale ones as they came up) grew
// with them, and sifting through it was a third of A*'s time. The cells come
// out in the same order: each time the least (key, cell) of the open cells'
// current keys.
class OpenCells {
 public:
  explicit OpenCells(std::size_t cells) : at_(cells, kNone) {}
  bool empty() const { return heap_.empty(); }
  /// Opens `cell` with `key`, or lowers its key to `key`.
  void put(std::size_t cell, double key) {
    std::size_t i = at_[cell];
    if (i == kNone) {
      i = heap_.size();
      heap_.push_back({key, cell});
    } else {
      heap_[i].key = key;
    }
    up(i);
  }
  Open pop() {
    const Open top = heap_.front();
    at_[top.cell] = kNone;
    const Open last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_.front() = last;
      at_[last.cell] = 0;
      down(0);
    }
    return top;
  }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  void place(std::size_t i, const Open& e) {
    heap_[i] = e;
    at_[e.cell] = i;
  }
  void up(std::size_t i) {
    const Open e = heap_[i];
    while (i > 0) {
      const std::size_t parent = (i - 1) / 2;
      if (!before(e, heap_[parent])) break;
      place(i, heap_[parent]);
      i = parent;
    }
    place(i, e);
  }
  void down(std::size_t i) {
    const Open e = heap_[i];
    const std::size_t n = heap_.size();
    for (;;) {
      std::size_t child = 2 * i + 1;
      if (child >= n) break;
      if (child + 1 < n && before(heap_[child + 1], heap_[child])) ++child;
      if (!before(heap_[child], e)) break;
      place(i, heap_[child]);
      i = child;
    }
    place(i, e);
  }
  std::vector<Open> heap_;
  std::vector<std::size_t> at_;  ///< each cell's place in heap_, kNone when not open
};

std::vector<Vec2> astar(const Vec2& start, const Vec2& goal, const Field& f,
                        const ClearPathParams& p) {
  Vec2 lo = start.cwiseMin(goal), hi = start.cwiseMax(goal);
  lo -= Vec2::Constant(p.margin);
  hi += Vec2::Constant(p.margin);
  const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / p.cell)) + 1;
  const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / p.cell)) + 1;
  const auto centre = [&](int i, int j) -> Vec2 { return lo + Vec2(i * p.cell, j * p.cell); };
  const auto cell_of = [&](const Vec2& q) {
    return std::pair<int, int>{static_cast<int>(std::lround((q.x() - lo.x()) / p.cell)),
                               static_cast<int>(std::lround((q.y() - lo.y()) / p.cell))};
  };
  const std::pair<int, int> start_cell = cell_of(start), goal_cell = cell_of(goal);
  const auto [si, sj] = start_cell;
  const auto [gi, gj] = goal_cell;
  const auto index = [nx](int i, int j) { return static_cast<std::size_t>(j) * nx + i; };
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  std::vector<double> cost(n, kInf);
  std::vector<std::int64_t> from(n, -1);
  std::vector<signed char> state(n, 0);  // 0 unknown, 1 free, -1 blocked
  // Cells, not the bindings: clang 14 (the fuzz build) cannot capture a binding.
  const auto free_cell = [&](int i, int j) {
    signed char& s = state[index(i, j)];
    const std::pair<int, int> c{i, j};
    if (s == 0) s = c == start_cell || c == goal_cell || f.clear(centre(i, j)) ? 1 : -1;
    return s == 1;
  };
  // A cell's crowding, once: up to eight neighbours relax into it.
  std::vector<double> crowding(n, -1);
  const auto crowding_of = [&](std::size_t m, const Vec2& q) {
    if (crowding[m] < 0) crowding[m] = f.crowding(q);
    return crowding[m];
  };
  double steps[3][3];
  for (int di = -1; di <= 1; ++di)
    for (int dj = -1; dj <= 1; ++dj) steps[di + 1][dj + 1] = p.cell * std::hypot(di, dj);
  OpenCells open(n);
  cost[index(si, sj)] = 0;
  open.put(index(si, sj), (goal - centre(si, sj)).norm());
  const std::size_t target = index(gi, gj);
  while (!open.empty()) {
    const auto [key, c] = open.pop();
    if (c == target) break;
    const int ci = static_cast<int>(c % nx), cj = static_cast<int>(c / nx);
    // (A stale key: none, with keys lowered in place; the rule stands.)
    if (key - (goal - centre(ci, cj)).norm() > cost[c] + 1e-12) continue;
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        if (di == 0 && dj == 0) continue;
        const int ni = ci + di, nj = cj + dj;
        if (ni < 0 || nj < 0 || ni >= nx || nj >= ny || !free_cell(ni, nj)) continue;
        const Vec2 q = centre(ni, nj);
        const double step = steps[di + 1][dj + 1];
        const std::size_t m = index(ni, nj);
        const double g = cost[c] + step * (1 + p.soft_weight * crowding_of(m, q));
        if (g + 1e-12 >= cost[m]) continue;
        cost[m] = g;
        from[m] = static_cast<std::int64_t>(c);
        open.put(m, g + (goal - q).norm());
      }
  }
  if (!std::isfinite(cost[target])) return {};
  std::vector<Vec2> cells;
  for (std::int64_t c = static_cast<std::int64_t>(target); c >= 0; c = from[c])
    cells.push_back(centre(static_cast<int>(c % nx), static_cast<int>(c / nx)));
  std::reverse(cells.begin(), cells.end());
  cells.front() = start;
  cells.back() = goal;
  return cells;
}

// Straight pieces where they are no tighter than the cells they replace (nor
// tighter than the soft distance asks).
std::vector<Vec2> shortcut(const std::vector<Vec2>& cells, const Field& f,
                           const ClearPathParams& p) {
  std::vector<Vec2> out{cells.front()};
  const double step = p.cell / 2;
  std::size_t i = 0;
  while (i + 1 < cells.size()) {
    std::size_t j = i + 1;
    double replaced = std::min(f.excess(cells[i]), f.excess(cells[j]));
    while (j + 1 < cells.size()) {
      const double with_next = std::min(replaced, f.excess(cells[j + 1]));
      const double wanted = std::min(with_next, p.soft - p.hard);
      if (f.segment_excess(cells[i], cells[j + 1], step) < wanted) break;
      replaced = with_next;
      ++j;
    }
    out.push_back(cells[j]);
    i = j;
  }
  return out;
}

// Chaikin corner cutting, kept only while it costs little clearance.
std::vector<Vec2> smooth(std::vector<Vec2> pts, const Field& f, const ClearPathParams& p) {
  for (int pass = 0; pass < 3 && pts.size() > 2; ++pass) {
    std::vector<Vec2> cut{pts.front()};
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      if (i > 0) cut.push_back(0.75 * pts[i] + 0.25 * pts[i + 1]);
      if (i + 2 < pts.size()) cut.push_back(0.25 * pts[i] + 0.75 * pts[i + 1]);
    }
    cut.push_back(pts.back());
    const double before = f.path_excess(pts, p.cell / 2);
    if (f.path_excess(cut, p.cell / 2) < std::min(0.5 * before, before - p.cell)) break;
    pts = std::move(cut);
  }
  // A Polyline needs distinct consecutive points.
  std::vector<Vec2> out{pts.front()};
  for (std::size_t i = 1; i < pts.size(); ++i)
    if ((pts[i] - out.back()).norm() > 1e-9) out.push_back(pts[i]);
  return out;
}

}  // namespace

std::optional<Polyline> plan_clear_path(const Vec2& start, const Vec2& goal,
                                        const std::vector<Vec2>& standing,
                                        const ClearPathParams& p) {
  if ((goal - start).norm() < 1e-9) return std::nullopt;
  std::vector<double> hard;
  for (const Vec2& c : standing) {
    const double d = std::min((start - c).norm(), (goal - c).norm());
    hard.push_back(std::min(p.hard, d - p.cell));
  }
  const auto [lo, hi] = plan_box(start, goal, p);
  const Field f(standing, std::move(hard), p.soft, lo, hi);
  const std::vector<Vec2> cells = astar(start, goal, f, p);
  if (cells.size() < 2) return std::nullopt;
  std::vector<Vec2> pts = smooth(shortcut(cells, f, p), f, p);
  if (pts.size() < 2) return std::nullopt;
  return Polyline(std::move(pts));
}

double path_clearance(const Polyline& path, const std::vector<Vec2>& centres, double step) {
  double d = kInf;
  const int n = std::max(1, static_cast<int>(std::ceil(path.length() / step)));
  for (int k = 0; k <= n; ++k) {
    const Vec2 q = path.point(path.length() * k / n);
    for (const Vec2& c : centres) d = std::min(d, (q - c).norm());
  }
  return d;
}

}  // namespace shoal
