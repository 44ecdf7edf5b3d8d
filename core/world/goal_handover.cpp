#include "world/goal_handover.h"

#include <stdexcept>

namespace shoal {

double wreck_keep(const DriveLimits& d) {
  return 2 * d.body_radius + 2 * d.half_axle + 0.02;
}

std::vector<std::size_t> handed_goals(const std::vector<Vec2>& goals, const std::vector<bool>& lost,
                                      const std::vector<Vec2>& at, double keep) {
  const std::size_t n = goals.size();
  if (lost.size() != n || at.size() != n)
    throw std::invalid_argument("handed_goals: one goal, loss and position per robot");
  const auto blocked = [&](const Vec2& g) {
    for (std::size_t j = 0; j < n; ++j)
      if (lost[j] && (at[j] - g).norm() < keep) return true;
    return false;
  };
  std::vector<std::size_t> out(n);
  std::vector<std::size_t> vacant;
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = i;
    if (lost[i] && !blocked(goals[i])) vacant.push_back(i);
  }
  for (std::size_t i = 0; i < n && !vacant.empty(); ++i) {
    if (lost[i] || !blocked(goals[i])) continue;
    std::size_t best = 0;
    for (std::size_t v = 1; v < vacant.size(); ++v)
      if ((goals[vacant[v]] - goals[i]).norm() < (goals[vacant[best]] - goals[i]).norm()) best = v;
    out[i] = vacant[best];
    vacant.erase(vacant.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return out;
}

std::vector<std::size_t> handed_goals(const std::vector<Vec2>& goals,
                                      const std::vector<RobotState>& troop, double keep) {
  std::vector<bool> lost;
  std::vector<Vec2> at;
  for (const RobotState& s : troop) {
    lost.push_back(s.lost);
    at.push_back(s.pose.position());
  }
  return handed_goals(goals, lost, at, keep);
}

}  // namespace shoal
