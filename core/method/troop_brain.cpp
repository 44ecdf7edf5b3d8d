#include "method/troop_brain.h"

#include <stdexcept>

#include "control/avoidance.h"
#include "geometry/hull.h"
#include "method/catch_up.h"
#include "method/commitment.h"
#include "method/troop_claim.h"
#include "method/troop_plan.h"

namespace shoal {
namespace {

const TroopSpec* troop_or_throw(const Scenario& s, RobotId self) {
  const TroopSpec* t = s.troop_of(self);
  if (!t) throw std::invalid_argument("robot " + std::to_string(self) + " is in no troop");
  return t;
}

}  // namespace

TroopBrain::TroopBrain(const Scenario& s, RobotId self)
    : scenario_(s),
      troop_(troop_or_throw(s, self)),
      self_(self),
      index_(robot_index(*troop_, self)),
      rules_(make_strategy_rules(s.strategy)),
      motion_(s, *troop_, index_),
      reunion_(s, *troop_),
      pair_(s, *troop_),
      cluster_(s, *troop_) {
  plan_.troop = troop_->id;
  plan_.leader = troop_->robots.front();
}

std::size_t TroopBrain::leader_index(const std::vector<RobotState>& troop) const {
  for (std::size_t i = 0; i < troop.size(); ++i)
    if (!troop[i].lost) return i;
  return 0;
}

Needs TroopBrain::needs(Tick k, const std::vector<RobotState>& troop) const {
  return needs(k, leader_index(troop));
}

Needs TroopBrain::needs(Tick k, std::size_t leader) const {
  Needs n;
  n.leads = leader == index_;
  n.groups_prev = n.leads && k > 0 && scenario_.troops.size() > 1;
  n.succession = k > 0 && prev_leader_ && *prev_leader_ != leader;
  // A follower acts on its leader's LocalInfo(k-1); after a succession the
  // whole troop goes on from the predecessor's last one, and the new leader
  // from its last GroupInfo too (the echo of its rank, option and orders).
  n.local_prev = k > 0 && (n.succession || (!n.leads && prev_leader_ == leader));
  n.own_prev = n.leads && n.succession && scenario_.troops.size() > 1;
  return n;
}

Decision TroopBrain::step(const Observation& obs) {
  if (obs.troop.size() != troop_->robots.size())
    throw std::invalid_argument("observation holds the wrong number of troop states");
  const std::size_t leader = leader_index(obs.troop);
  const bool leads = leader == index_;
  const bool succeeds = leads && prev_leader_ && *prev_leader_ != leader;
  if ((!leads || succeeds) && obs.local_prev) plan_ = *obs.local_prev;
  if (succeeds && obs.own_prev) {
    own_group_ = *obs.own_prev;
    cluster_.take_over(*obs.own_prev, *rules_);
  }
  Decision d;
  // The troop stands still when its last commitment refused its intent, and
  // when a new leader takes over from a plan older than k - 1 (its
  // predecessor fell silent): nothing committed this motion.
  const bool new_leader = prev_leader_ && *prev_leader_ != leader;
  const bool held = plan_.stand_still || (new_leader && plan_.tick + 1 < obs.tick);
  const double speed = held ? 0.0 : plan_.commit_speed;
  motion_.set_released_from(pair_.released_from());
  d.command = finish(motion_.execute(obs, leader, plan_), obs.troop[index_], obs.tick, speed);
  if (leads) {
    const Twist applied = from_wheels(d.command.wheels, scenario_.drive.half_axle);
    plan_ = coordinate(obs, applied);
    Commitment c = commitment(obs, speed);
    // Held: refused, or committed to standing when no speed above 0 cleared
    // the others (a troop its plan halts asks for 0 and is not held).
    const bool halted = has_clusters(scenario_) && plan_.speed_cap == 0;
    plan_.stand_still = c.hold || (c.speed == 0 && !halted);
    plan_.commit_speed = c.speed;
    d.local = plan_;
    d.group = group_info(obs, applied, plan_);
    d.group->commit = std::move(c.commit);
    d.group->intent = std::move(c.intent);
    d.group->intent_speed = c.intent_speed;
    own_group_ = d.group;
  }
  prev_leader_ = leader;
  return d;
}

WheelCommand TroopBrain::finish(const Twist& desired, const RobotState& me, Tick k,
                                double speed) const {
  WheelCommand c;
  c.id = self_;
  c.tick = k;
  if (me.arrived || me.lost) return c;  // latched: an arrived robot stays put
  if (speed == 0) return c;             // the troop's commitment holds it
  DriveLimits limits = scenario_.drive;
  if (speed > 0) limits.v_max = std::min(limits.v_max, speed);  // as committed
  const Avoided a = avoid_collisions(desired, me.rays, scenario_.avoidance);
  c.wheels = to_wheels(saturate(a.u, limits), scenario_.drive.half_axle);
  c.avoiding = a.active;
  return c;
}
Commitment TroopBrain::commitment(const Observation& obs, double speed) const {
  const ReachParams p = reach_params(scenario_);
  CommitInput in;
  in.k = obs.tick;
  in.speed = speed < 0 ? p.v_max : std::min(speed, p.v_max);
  // With more than two troops a troop its plan halts (waiting, or standing
  // where it made way) asks for nothing: the others pass it by its robots,
  // not by the reach of robots that will not move.
  if (has_clusters(scenario_) && plan_.speed_cap == 0) in.ask = 0;
  for (const RobotState& r : obs.troop) {
    if (r.lost) continue;
    in.poses.push_back(r.pose);
    in.arrived.push_back(r.arrived);
  }
  return commit_tick(in, own_group_ ? &*own_group_ : nullptr, obs.groups_prev, p);
}

LocalInfo TroopBrain::coordinate(const Observation& obs, const Twist& applied) {
  LocalInfo p = plan_;
  const RobotState& me = obs.troop[index_];
  p.troop = troop_->id;
  p.tick = obs.tick;
  p.leader = self_;
  p.leader_pose = me.pose;
  p.leader_twist = applied;
  decide(p, obs);
  if (p.mode == TroopMode::unification) reunion_.unify(p, obs, leader_index(obs.troop), *rules_);
  if (me.arrived && in_formation(p.mode)) p.mode = TroopMode::arrived;
  // The way round what stands starts where this leader is: not from a
  // predecessor's last GroupInfo, which stands at its wreck.
  const GroupInfo* own = own_group_ && own_group_->leader == self_ ? &*own_group_ : nullptr;
  motion_.go_round_parked(obs, p.mode, own, *rules_);
  motion_.end_detour(obs, p.mode, own);
  // With more than two troops the followers learn what stands round them
  // from their leader (they hear no other troop).
  p.standing.clear();
  if (has_clusters(scenario_) && rules_->arbitrates_clusters())
    p.standing = standing_near(obs.groups_prev, me.pose.position(), claim_params(scenario_));
  return p;
}

// The troop's side of the method at tick k, on the pair stamped k - 1: a
// cluster's arbitration when one binds the troop, else the two-troop decision
// and the troop's answer to it.
void TroopBrain::decide(LocalInfo& p, const Observation& obs) {
  if (!own_group_) return;
  // Parking robots are on their own paths: nothing to decide for the troop.
  if (p.maneuver == Maneuver::park) return;
  if (cluster_.obey(p, obs, *own_group_, pair_, motion_, *rules_)) return;
  if (const GroupInfo* peer = pair_.decide(p, obs, *own_group_, cluster_.arbiter(), *rules_))
    pair_.answer(p, obs, *own_group_, *peer, motion_, *rules_);
}

GroupInfo TroopBrain::group_info(const Observation& obs, const Twist& u, const LocalInfo& p) const {
  GroupInfo g;
  const RobotState& me = obs.troop[index_];
  g.troop = troop_->id;
  g.tick = obs.tick;
  g.leader = self_;
  g.target = troop_->target;
  g.initial_distance = (troop_->target - troop_->start.position()).norm();
  g.remaining_distance = (troop_->target - me.pose.position()).norm();
  g.cruise_speed = troop_->cruise_speed;
  g.leader_pose = me.pose;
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
  // A cluster's arbitration is not a two-troop decision: nothing to inherit.
  const bool pairwise = p.risk && !cluster_.obeys();
  g.decision_epoch = pairwise ? p.epoch : 0;
  g.decision_peer = pairwise ? p.peer : 0;
  g.decision_priority = pairwise ? (p.priority ? troop_->id : p.peer) : 0;
  g.mode = p.mode;
  g.plan_rank = cluster_.rank();
  g.plan_option = cluster_.choice().option;
  g.plan_against = cluster_.choice().against;
  g.plan_speed_cap = cluster_.choice().speed_cap;
  g.plan_spot = cluster_.choice().spot;
  if (cluster_.arbiter()) g.orders = cluster_.arbiter()->orders().current();
  const double speed = route_speed(scenario_, *troop_, obs.troop, index_, obs.tick, p,
                                   obs.groups_prev, pair_.released_from());
  g.claim = troop_claim(scenario_, *troop_, obs.troop, motion_.goals(), p, motion_.way_ahead(me),
                        obs.tick, speed);
  return g;
}

}  // namespace shoal
