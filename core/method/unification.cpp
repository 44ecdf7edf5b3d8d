#include "method/unification.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "geometry/angle.h"
#include "geometry/clear_path.h"

namespace shoal {

std::vector<int> proximity_sets(const std::vector<RobotState>& robots, double r_p) {
  const std::size_t n = robots.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (robots[i].lost || robots[j].lost) continue;
      const double d = (robots[i].pose.position() - robots[j].pose.position()).norm();
      if (d < 2 * r_p) parent[find(j)] = find(i);
    }
  std::vector<int> set(n, -1);
  std::vector<int> index_of_root(n, -1);
  int next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (robots[i].lost) continue;
    const std::size_t r = find(i);
    if (index_of_root[r] < 0) index_of_root[r] = next++;
    set[i] = index_of_root[r];
  }
  return set;
}

int set_count(const std::vector<int>& sets) {
  int m = -1;
  for (int s : sets) m = std::max(m, s);
  return m + 1;
}

std::size_t elect_set_leader(const std::vector<RobotState>& robots,
                             const std::vector<std::size_t>& members, const Vec2& target) {
  double max_d = 0;
  for (std::size_t i : members)
    max_d = std::max(max_d, (target - robots[i].pose.position()).norm());
  const double n = static_cast<double>(members.size());
  std::size_t best = members.front();
  double best_f = 0;
  bool first = true;
  for (std::size_t i : members) {
    const Vec2 to = target - robots[i].pose.position();
    const double d = to.norm();
    const double heading_err =
        d > 0 ? std::abs(wrap_pi(robots[i].pose.theta - std::atan2(to.y(), to.x()))) : 0.0;
    const double f = (1 / n) * ((max_d > 0 ? d / max_d : 0.0) + heading_err / kPi);
    if (first || f < best_f || (f == best_f && robots[i].id < robots[best].id)) {
      best = i;
      best_f = f;
      first = false;
    }
  }
  return best;
}

std::optional<Vec2> reunion_via(const Vec2& from, const Vec2& slot, const std::vector<Vec2>& parked,
                                double hard) {
  // A corner this close to the robot is where it stands already: the next one.
  constexpr double kReached = 0.02;
  if (parked.empty() || (slot - from).norm() < kReached) return std::nullopt;
  if (path_clearance(Polyline::straight(from, slot), parked) >= hard) return std::nullopt;
  ClearPathParams cp;
  cp.hard = hard;
  cp.soft = hard + 0.03;
  cp.cell = 0.02;  // as the detour round a parked troop
  // The box round start and slot leaves room to pass, at the soft distance,
  // a parked robot that stands on the straight way near either end.
  cp.margin = cp.soft + 0.3;
  // Only robots near the box can shape the way (planning against every parked
  // troop of a crowded arena: many-n8-s8 17 s in-process, 14 s with this).
  const Vec2 reach = Vec2::Constant(cp.margin + cp.soft);
  const Vec2 lo = from.cwiseMin(slot) - reach, hi = from.cwiseMax(slot) + reach;
  std::vector<Vec2> near;
  for (const Vec2& c : parked)
    if ((c.array() >= lo.array()).all() && (c.array() <= hi.array()).all()) near.push_back(c);
  const auto path = plan_clear_path(from, slot, near, cp);
  if (!path) return std::nullopt;
  const auto& pts = path->points();
  // The first point of the planned way past where the robot stands: the end
  // of its first straight piece (corners are cut, so not always a corner).
  for (std::size_t i = 1; i + 1 < pts.size(); ++i)
    if ((pts[i] - from).norm() >= kReached) return pts[i];
  // The planner found the straight way good enough (it relaxes the hard
  // distance next to the start and the slot): steer for the slot.
  return std::nullopt;
}

}  // namespace shoal
