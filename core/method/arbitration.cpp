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

std::vector<TroopId> live_troops(const Scenario& s, const std::map<RobotId, Tick>& lost_at,
                                 Tick k) {
  std::vector<TroopId> live;
  for (const TroopSpec& t : s.troops)
    for (RobotId r : t.robots)
      if (!lost_at.count(r) || lost_at.at(r) > k) {
        live.push_back(t.id);
        break;
      }
  return live;
}

}  // namespace shoal
