#include "method/troop_brain.h"

#include <stdexcept>

#include "control/avoidance.h"
#include "control/sbc.h"
#include "geometry/hull.h"

namespace shoal {

TroopBrain::TroopBrain(const Scenario& s, RobotId self) : scenario_(s), self_(self) {
  troop_ = s.troop_of(self, &index_);
  if (!troop_) throw std::invalid_argument("robot " + std::to_string(self) + " is in no troop");
}

std::size_t TroopBrain::leader_index(const std::vector<RobotState>& troop) const {
  for (std::size_t i = 0; i < troop.size(); ++i)
    if (!troop[i].lost) return i;
  return 0;
}

Needs TroopBrain::needs(Tick k, const std::vector<RobotState>& troop) const {
  Needs n;
  const std::size_t leader = leader_index(troop);
  n.leads = leader == index_;
  n.groups_prev = n.leads && k > 0 && scenario_.troops.size() > 1;
  // A follower needs the LocalInfo(k-1) of a leader that led at k-1 too: after
  // a succession the new leader published nothing at k-1.
  n.local_prev = !n.leads && k > 0 && prev_leader_ == leader;
  return n;
}

Decision TroopBrain::step(const Observation& obs) {
  if (obs.troop.size() != troop_->robots.size())
    throw std::invalid_argument("observation holds the wrong number of troop states");
  const std::size_t leader = leader_index(obs.troop);
  Decision d = leader == index_ ? lead(obs, index_) : follow(obs, index_, leader);
  prev_leader_ = leader;
  return d;
}

WheelCommand TroopBrain::finish(const Twist& desired, const RobotState& me, Tick k) const {
  WheelCommand c;
  c.id = self_;
  c.tick = k;
  if (me.arrived || me.lost) return c;  // latched: an arrived robot stays put
  const Avoided a = avoid_collisions(desired, me.rays, scenario_.avoidance);
  c.wheels = to_wheels(saturate(a.u, scenario_.drive), scenario_.drive.half_axle);
  c.avoiding = a.active;
  return c;
}

Decision TroopBrain::lead(const Observation& obs, std::size_t me) {
  const RobotState& st = obs.troop[me];
  const Pose2 goal = goal_pose(scenario_, *troop_, me);
  if (route_for_ != me) {
    // A new leader (at start, or by succession) drives straight to its own goal.
    route_ = PathFollower(Polyline::straight(st.pose.position(), goal.position()).resampled(0.05),
                          scenario_.frenet);
    route_for_ = me;
  }
  const double dist = std::hypot(goal.x - st.pose.x, goal.y - st.pose.y);
  const double v = std::min(troop_->cruise_speed, scenario_.method.final_gain * dist);
  Twist u{};
  // Closer than this the final-approach speed is below the arrival speed anyway.
  constexpr double kStopDistance = 0.002;
  if (dist > kStopDistance) u = route_->step(st.pose, v, scenario_.dt);
  if (u.v < 0) u = {};  // a leader that would need v < 0 stops

  Decision d;
  d.command = finish(u, st, obs.tick);
  const Twist applied = from_wheels(d.command.wheels, scenario_.drive.half_axle);
  LocalInfo li;
  li.troop = troop_->id;
  li.tick = obs.tick;
  li.leader = self_;
  li.leader_pose = st.pose;
  li.leader_twist = applied;
  li.mode = st.arrived ? TroopMode::arrived : TroopMode::maintenance;
  d.local = li;
  d.group = group_info(obs, me, applied);
  return d;
}

GroupInfo TroopBrain::group_info(const Observation& obs, std::size_t me, const Twist& u) const {
  GroupInfo g;
  g.troop = troop_->id;
  g.tick = obs.tick;
  g.leader = self_;
  g.target = troop_->target;
  g.initial_distance = (troop_->target - troop_->start.position()).norm();
  g.remaining_distance = (troop_->target - obs.troop[me].pose.position()).norm();
  g.cruise_speed = troop_->cruise_speed;
  g.leader_pose = obs.troop[me].pose;
  g.leader_twist = u;
  std::vector<Vec2> pts;
  std::vector<std::size_t> which;
  for (std::size_t i = 0; i < obs.troop.size(); ++i) {
    g.energy += obs.troop[i].energy;
    if (obs.troop[i].lost) continue;
    pts.push_back(obs.troop[i].pose.position());
    which.push_back(i);
  }
  g.size = static_cast<std::uint32_t>(pts.size());
  const HullSummary h = summarize_hull(pts);
  for (std::size_t k : h.indices) {
    if (g.hull.size() == kMaxHullPostures) break;
    g.hull.push_back({obs.troop[which[k]].id, obs.troop[which[k]].pose});
  }
  g.centroid = h.centroid;
  g.hull_radius = h.radius;
  return g;
}

Decision TroopBrain::follow(const Observation& obs, std::size_t me, std::size_t leader) {
  const RobotState& st = obs.troop[me];
  const RobotState& ls = obs.troop[leader];
  const Slot slot = slot_relative(troop_->formation, leader, me, scenario_.sbc.d);
  const Twist u = sbc_command(ls.pose, ls.applied, st.pose, slot, scenario_.sbc, scenario_.drive);
  Decision d;
  d.command = finish(u, st, obs.tick);
  return d;
}

}  // namespace shoal
