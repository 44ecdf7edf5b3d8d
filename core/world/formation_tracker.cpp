#include "world/formation_tracker.h"

#include <algorithm>
#include <cmath>

namespace shoal {

FormationTracker::FormationTracker(const Scenario& s) : s_(s) {
  for (const auto& t : s.troops) axles_[t.id] = formation_axles(t.formation, s.sbc.d);
}

void FormationTracker::record(const World& w) {
  const auto& states = w.states();
  for (const auto& t : s_.troops) {
    const std::vector<Vec2>& axles = axles_.at(t.id);
    std::vector<const RobotState*> troop;
    for (RobotId id : t.robots) troop.push_back(&states[w.index_of(id)]);
    std::size_t leader = 0;
    while (leader < troop.size() && troop[leader]->lost) ++leader;
    if (leader == troop.size()) continue;
    Sample smp{w.tick(), troop[leader]->applied.v, 0.0, 0};
    for (std::size_t j = 0; j < troop.size(); ++j) {
      if (j == leader || troop[j]->lost) continue;
      const Slot slot = slot_relative(axles, leader, j, s_.sbc.d);
      const Vec2 err =
          control_point(troop[j]->pose, s_.sbc.d) - slot_point(troop[leader]->pose, slot);
      smp.sum_sq += err.squaredNorm();
      ++smp.n;
    }
    samples_[t.id].push_back(smp);
  }
}

std::optional<FormationTracker::Window> FormationTracker::cruise_window(TroopId t) const {
  const auto it = samples_.find(t);
  const TroopSpec* spec = s_.troop(t);
  if (it == samples_.end() || !spec) return std::nullopt;
  // A relative tolerance: saturation may scale the cruise speed by an ulp or so.
  const double cruise = spec->cruise_speed * (1 - 1e-6);
  std::optional<Window> w;
  for (const Sample& smp : it->second) {
    if (smp.leader_v < cruise) continue;
    if (!w) w = Window{smp.tick, smp.tick};
    w->to = smp.tick;
  }
  return w;
}

std::optional<double> FormationTracker::rms(TroopId t, const InFormation& held) const {
  const auto w = cruise_window(t);
  if (!w) return std::nullopt;
  double sum = 0;
  std::size_t n = 0;
  for (const Sample& smp : samples_.at(t))
    if (smp.tick >= w->from && smp.tick <= w->to && (!held || held(t, smp.tick))) {
      sum += smp.sum_sq;
      n += smp.n;
    }
  if (n == 0) return std::nullopt;
  return std::sqrt(sum / static_cast<double>(n));
}

std::optional<double> FormationTracker::rms_all(const InFormation& held) const {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& [t, smps] : samples_) {
    const auto w = cruise_window(t);
    if (!w) continue;
    for (const Sample& smp : smps)
      if (smp.tick >= w->from && smp.tick <= w->to && (!held || held(t, smp.tick))) {
        sum += smp.sum_sq;
        n += smp.n;
      }
  }
  if (n == 0) return std::nullopt;
  return std::sqrt(sum / static_cast<double>(n));
}

}  // namespace shoal
