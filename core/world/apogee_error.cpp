#include "world/apogee_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/sbc.h"

namespace shoal {

std::optional<double> apogee_error(const Scenario& s, const World& w, const PoseTrails& trails,
                                   const LocalInfo& split, const SubLeaderPlan& sp, Tick from,
                                   Tick to) {
  const auto index = [&](RobotId id) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < w.setups().size(); ++i)
      if (w.setups()[i].id == id && i < trails.size()) return i;
    return std::nullopt;
  };
  const auto lost_by = [&](std::size_t i, Tick k) {
    const auto& lost = w.tallies()[i].lost_tick;
    return lost && *lost <= k;
  };
  const auto lead = index(sp.robot);
  if (!lead || trails[*lead].empty()) return std::nullopt;
  const std::vector<Pose2>& path = trails[*lead];
  const Tick last = std::min<Tick>(to, path.size() - 1);
  // A sub-leader lost in its bypass leaves its wreck, not its lobe, to judge.
  if (from > last || lost_by(*lead, last)) return std::nullopt;
  Tick at = from;
  double nearest = std::numeric_limits<double>::infinity();
  for (Tick k = from; k <= last; ++k) {
    const double d = (path[k].position() - sp.apogee).norm();
    if (d < nearest) nearest = d, at = k;
  }
  const double theta_f = std::atan2(split.forward.y(), split.forward.x());
  std::optional<double> worst;
  for (const Assignment& a : split.assignments) {
    if (a.role != Role::flock || a.ref != sp.robot) continue;
    const auto f = index(a.robot);
    if (!f || trails[*f].size() <= at || lost_by(*f, at)) continue;
    const Vec2 place = path[at].position() +
                       a.l_d * Vec2(std::cos(theta_f + a.psi_d), std::sin(theta_f + a.psi_d));
    const double e = (control_point(trails[*f][at], s.sbc.d) - place).norm();
    worst = std::max(worst.value_or(0.0), e);
  }
  return worst;
}

}  // namespace shoal
