#include "method/crossing_speed.h"

#include <algorithm>
#include <cmath>

#include "control/clearance.h"
#include "method/bypass_lane.h"
#include "method/follower_room.h"
#include "method/way_separation.h"

namespace shoal {
namespace {

/// n as a troop driving on to its target at `speed`, for predicted_separation.
GroupInfo driving_on(const CrossingTroop& n, double speed) {
  GroupInfo g;
  g.leader_pose = {n.leader.x(), n.leader.y(), 0};
  g.target = n.target;
  g.cruise_speed = speed;
  for (const Vec2& q : n.robots) g.hull.push_back({0, {q.x(), q.y(), 0}});
  return g;
}

}  // namespace

bool crossing_behind(const CrossingTroop& n, const GroupInfo& p, double clearance) {
  if (p.mode == TroopMode::arrived || n.robots.empty()) return false;
  const Vec2 h = p.leader_pose.heading() * (p.leader_twist.v < 0 ? -1.0 : 1.0);
  const Vec2 way = n.target - n.leader;
  if (way.norm() < 1e-9 || std::abs(cross(h, way.normalized())) < kCrossingSine) return false;
  if (h.dot(n.leader - p.centroid) >= 0) return false;  // P has not passed n's leader yet
  // Lateral offsets from P's line, positive on the side n is bound for.
  const double side = cross(h, way) > 0 ? 1.0 : -1.0;
  const auto lateral = [&](const Vec2& q) { return side * cross(h, q - p.centroid); };
  const double edge = p.hull_radius + clearance + kWaysMargin;
  double n_radius = 0;
  Vec2 mid = Vec2::Zero();
  for (const Vec2& q : n.robots) mid += q / static_cast<double>(n.robots.size());
  for (const Vec2& q : n.robots) n_radius = std::max(n_radius, (q - mid).norm());
  if (lateral(n.leader) < -(edge + 2 * n_radius)) return false;  // not near P's way yet
  double last = lateral(n.robots.front());
  for (const Vec2& q : n.robots) last = std::min(last, lateral(q));
  return last < edge;
}

double crossing_speed(const Scenario& s, const CrossingTroop& n,
                      const std::vector<GroupInfo>& others, TroopId yielded_to, double route,
                      double room) {
  const double v = s.drive.v_max;
  const double fast = std::max(route, roomy_speed(kLobeSpeedShare * v, v, room));
  if (!(fast > route) || yielded_to == 0) return route;
  const double c = clearance(s.drive.body_radius);
  const bool crossing = std::any_of(others.begin(), others.end(), [&](const GroupInfo& p) {
    return p.troop == yielded_to && crossing_behind(n, p, c);
  });
  if (!crossing) return route;
  const auto clear_at = [&](double speed) {
    const GroupInfo on = driving_on(n, speed);
    return std::all_of(others.begin(), others.end(), [&](const GroupInfo& p) {
      return predicted_separation(on, p, kWaysHorizon) >= c + kWaysMargin;
    });
  };
  if (clear_at(fast)) return fast;
  // Too near another troop at the faster speed: the speed its followers always
  // keep up with, if that one keeps clear.
  const double sure = std::max(route, kLobeSpeedShare * v);
  return sure < fast && sure > route && clear_at(sure) ? sure : route;
}

CrossingTroop crossing_troop(const std::vector<RobotState>& troop, const Vec2& leader,
                             const Vec2& target) {
  CrossingTroop n{{}, leader, target};
  for (const RobotState& r : troop)
    if (!r.lost) n.robots.push_back(r.pose.position());
  return n;
}

}  // namespace shoal
