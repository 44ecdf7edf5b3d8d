#include "method/catch_up.h"

#include <algorithm>

#include "formation/formation.h"
#include "geometry/polyline.h"
#include "method/crossing_speed.h"
#include "method/follower_room.h"

namespace shoal {

double lateness(const Scenario& s, const TroopSpec& t, const Vec2& leader, Tick k) {
  const Vec2 u = route_direction(t);
  const double done = u.dot(leader - t.start.position());
  return static_cast<double>(k) * s.dt - done / t.cruise_speed;
}

double route_speed(const Scenario& s, const TroopSpec& t, const Vec2& leader, Tick k,
                   const LocalInfo& plan, bool way_clear) {
  const double cruise = t.cruise_speed;
  if (!s.catch_up || plan.mode != TroopMode::reaching || plan.risk || !way_clear) return cruise;
  const double late = lateness(s, t, leader, k);
  if (!(late > 0)) return cruise;
  const double fastest = std::max(cruise, kCatchUpShare * s.drive.v_max);
  const double left = std::max(0.0, route_direction(t).dot(t.target - leader));
  // On time at the target: the rest of the route in its planned time less the lateness.
  const double time_for_rest = left / cruise - late;
  if (time_for_rest <= left / fastest) return fastest;
  return std::clamp(left / time_for_rest, cruise, fastest);
}

double route_speed(const Scenario& s, const TroopSpec& t, const std::vector<RobotState>& troop,
                   std::size_t leader, Tick k, const LocalInfo& plan,
                   const std::vector<GroupInfo>& others, TroopId yielded_to) {
  const Vec2 at = troop.at(leader).pose.position();
  const double route = route_speed(s, t, at, k, plan, way_clear_to_catch_up(others, t, at));
  if (!in_formation(plan.mode) || plan.risk || yielded_to == 0) return route;
  const double room =
      formation_room(s, formation_axles(t.formation, s.sbc.d), troop, leader, s.drive.v_max);
  return crossing_speed(s, crossing_troop(troop, at, t.target), others, yielded_to, route, room);
}

bool way_clear_to_catch_up(const std::vector<GroupInfo>& others, const TroopSpec& t,
                           const Vec2& leader) {
  const Vec2 u = route_direction(t);
  for (const GroupInfo& g : others) {
    const bool ahead = u.dot(g.centroid - leader) > -g.hull_radius;
    if (ahead && distance_to_segment(g.centroid, leader, t.target) < kCatchUpKeep + g.hull_radius)
      return false;
  }
  return true;
}

}  // namespace shoal
