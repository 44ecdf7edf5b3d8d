#pragma once
// GroupInfo samples of small troops, for the tests of what leaders compute
// from each other's samples alone (cluster order, planner).
#include <cmath>

#include "method/messages.h"

namespace shoal::test {

/// A troop of three robots in a wedge about `centre`, its leader at the
/// front, heading for `target` at 0.08 m/s; `remaining` sets its f (more
/// left: higher f). No claim: a test gives it the one it needs.
inline GroupInfo wedge_troop(TroopId id, Vec2 centre, Vec2 target, double remaining, Tick tick) {
  GroupInfo g;
  g.troop = id;
  g.tick = tick;
  g.target = target;
  g.cruise_speed = 0.08;
  g.initial_distance = 4;
  g.remaining_distance = remaining;
  g.size = 3;
  const Vec2 u = (target - centre).normalized();
  const Vec2 n(-u.y(), u.x());
  const double th = std::atan2(u.y(), u.x());
  const Vec2 lead = centre + 0.06 * u;
  g.leader_pose = {lead.x(), lead.y(), th};
  g.leader_twist = {0.08, 0};
  for (const Vec2& p :
       {lead, Vec2(centre - 0.06 * u + 0.08 * n), Vec2(centre - 0.06 * u - 0.08 * n)})
    g.hull.push_back({static_cast<RobotId>(g.hull.size() + 1 + id * 100), {p.x(), p.y(), th}});
  g.centroid = centre;
  g.hull_radius = 0.1;
  return g;
}

}  // namespace shoal::test
