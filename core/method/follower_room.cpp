#include "method/follower_room.h"

#include <algorithm>
#include <cmath>

#include "control/drive.h"
#include "control/flocking.h"
#include "control/sbc.h"
#include "formation/formation.h"
#include "method/motion.h"

namespace shoal {
namespace {

// The leader's twist at `top` on the curvature it drives now.
Twist at_top(const Twist& applied, double top) {
  return {top, applied.v > 1e-6 ? applied.w * top / applied.v : 0.0};
}

}  // namespace

double formation_room(const Scenario& s, const std::vector<Vec2>& axles,
                      const std::vector<RobotState>& troop, std::size_t leader, double top) {
  if (leader >= troop.size() || leader >= axles.size()) return 1.0;
  const RobotState& lead = troop[leader];
  const Twist u = at_top(lead.applied, top);
  double room = 1.0;
  for (std::size_t i = 0; i < troop.size() && i < axles.size(); ++i) {
    if (i == leader || troop[i].lost || troop[i].arrived) continue;
    const Slot slot = slot_relative(axles, leader, i, s.sbc.d);
    const Twist law = sbc_law(lead.pose, u, troop[i].pose, slot, s.sbc);
    room = std::min(room, drive_share(law, s.drive));
  }
  return room;
}

double flock_room(const Scenario& s, const TroopSpec& t, const std::vector<RobotState>& troop,
                  std::size_t subleader, const LocalInfo& plan, double top) {
  if (subleader >= troop.size()) return 1.0;
  const RobotState& lead = troop[subleader];
  const Twist u = at_top(lead.applied, top);
  const double theta_f = std::atan2(plan.forward.y(), plan.forward.x());
  double room = 1.0;
  for (const Assignment& a : plan.assignments) {
    if (a.role != Role::flock || a.ref != lead.id) continue;
    const std::size_t i = robot_index(t, a.robot);
    if (i >= troop.size() || troop[i].lost || troop[i].arrived) continue;
    const Twist law = flock_law(lead.pose, u, troop[i].pose, a.l_d, a.psi_d, theta_f, s.sbc);
    room = std::min(room, drive_share(law, s.drive));
  }
  return room;
}

double roomy_speed(double sure, double top, double room) {
  return std::min(top, std::max(sure, room * top));
}

}  // namespace shoal
