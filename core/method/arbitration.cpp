// The form a cluster's order takes on the wire, and the parameters every
// leader's fallback and the coordinator rank by.
#include "method/arbitration.h"

#include <algorithm>

#include "control/drive.h"
#include "method/troop_plan.h"

namespace shoal {

std::vector<TroopId> Arbitration::members() const {
  std::vector<TroopId> m = order();
  std::sort(m.begin(), m.end());
  return m;
}

std::vector<TroopId> Arbitration::order() const {
  std::vector<TroopId> m{priority};
  if (active) m.push_back(active);
  m.insert(m.end(), standby.begin(), standby.end());
  return m;
}

ArbiterParams arbiter_params(const Scenario& s) {
  ArbiterParams ap;
  ap.risk = risk_params(s);
  ap.v_ceiling = speed_ceiling(0, s.drive);
  ap.e0 = s.energy.e0;
  ap.body_radius = s.drive.body_radius;
  return ap;
}

bool published_at(const TroopSpec& t, const std::map<RobotId, Tick>& lost_at,
                  const std::set<RobotId>& silent, Tick k) {
  for (RobotId r : t.robots) {
    const auto l = lost_at.find(r);
    if (l == lost_at.end() || l->second > k) return true;  // it leads at k, and acts
    if (l->second == k && silent.count(r)) return false;   // it led at k, and fell silent
  }
  return false;
}

std::vector<TroopId> live_troops(const Scenario& s, const std::map<RobotId, Tick>& lost_at, Tick k,
                                 const std::set<RobotId>& silent) {
  std::vector<TroopId> live;
  for (const TroopSpec& t : s.troops)
    if (published_at(t, lost_at, silent, k)) live.push_back(t.id);
  return live;
}

}  // namespace shoal
