#include "method/cluster_role.h"

#include <algorithm>

#include "method/motion.h"
#include "method/pair_decision.h"
#include "method/risk.h"
#include "method/troop_brain.h"
#include "method/troop_plan.h"

namespace shoal {

ClusterRole::ClusterRole(const Scenario& s, const TroopSpec& t) : scenario_(s), troop_(&t) {
  if (s.troops.size() > 2)
    for (const TroopSpec& u : s.troops) formation_radius_[u.id] = formation_radius(s, u);
}

// More than two troops in one risk cluster (ALGORITHM.md section 5): every
// leader runs the same Arbiter on the same samples stamped k - 1 (the
// coordinator's rule, as its fallback), so they agree on the priority troop,
// the active one and those on standby. Returns whether the cluster decided.
bool ClusterRole::obey(LocalInfo& p, const Observation& obs, const GroupInfo& own,
                       PairDecision& pair, TroopMotion& motion, const StrategyRules& rules) {
  if (scenario_.troops.size() < 3 || !rules.arbitrates_clusters()) return false;
  if (!arbiter_) arbiter_.emplace(arbiter_params(scenario_));
  std::vector<GroupInfo> groups = obs.groups_prev;
  groups.push_back(own);
  std::vector<TroopId> live;
  for (const GroupInfo& g : groups) live.push_back(g.troop);
  // A sample of k - 1 missing (realtime): the arbitrations in force hold.
  const Tick stamp = obs.tick - 1;
  if (own.tick == stamp) arbiter_->update(stamp, groups, live);
  // A live coordinator's word stands over the fallback's (and is carried on by
  // it, should the coordinator be lost).
  if (obs.arbitrations_prev)
    for (const Arbitration& c : *obs.arbitrations_prev) {
      const auto m = c.members();
      if (std::binary_search(m.begin(), m.end(), troop_->id)) arbiter_->adopt(c);
    }
  const Arbitration* a = arbiter_->of(troop_->id);
  const auto sample_of = [&](TroopId t) -> const GroupInfo* {
    for (const GroupInfo& g : obs.groups_prev)
      if (g.troop == t) return &g;
    return nullptr;
  };
  if (!a) {
    yield_room_ = 0;
    if (obeyed_epoch_ == 0) return false;
    // Through: back to the troop's own way, as when a two-troop risk clears.
    pair.cluster_cleared(p.epoch, obeyed_priority_);
    obeyed_epoch_ = 0;
    // Half-way round a troop it has not yet cleared, the troop goes on with
    // that bypass as a two-troop decision (echoed, so that troop inherits it).
    if (const GroupInfo* B = unfinished_bypass(p, obs, own, pair)) {
      p.risk = true;
      p.priority = false;
      p.peer = B->troop;
      pair.latch_follows(false);
      return false;
    }
    PairDecision::clear_risk(p);
    return false;
  }
  // (A decision whose active troop was handed over keeps its epoch.)
  const bool fresh_decision = obeyed_epoch_ != a->epoch || obeyed_active_ != a->active;
  obeyed_epoch_ = a->epoch;
  obeyed_active_ = a->active;
  obeyed_priority_ = a->priority;
  p.risk = true;
  p.epoch = a->epoch;
  const double r = scenario_.drive.body_radius;
  const RiskParams rp = risk_params(scenario_);
  // Room for the lobes of a bypass around the priority troop: a troop that
  // waits for it keeps the widest other member's formation (plus clearance)
  // farther back than its corridor's edge, so that nobody's lobe comes down on
  // it. (The formation from the scenario, not the current hull: a hull spread
  // by a bypass would move the line past a troop already waiting.)
  yield_room_ = 0;
  for (TroopId t : a->members())
    if (t != a->priority && t != troop_->id)
      if (auto f = formation_radius_.find(t); f != formation_radius_.end())
        yield_room_ = std::max(yield_room_, 2 * f->second + rp.clearance);
  if (a->priority == troop_->id) {
    p.priority = true;
    p.peer = a->active;
    if (fresh_decision) {
      p.maneuver = Maneuver::none;
      p.speed_cap = -1;
      if (p.mode == TroopMode::bifurcation) p.mode = TroopMode::unification;
    }
    return true;
  }
  p.priority = false;
  if (p.mode == TroopMode::arrived) {
    // An arrived troop stands where it ends, whatever its role: the others go round it.
    p.peer = a->priority;
    p.maneuver = Maneuver::none;
    p.speed_cap = -1;
    return true;
  }
  // Half-way round a troop (the priority one, or one an earlier arbitration
  // had it avoid), a troop finishes that bypass before it takes another role:
  // its lobes cannot come back across that troop's corridor.
  if (const GroupInfo* B = unfinished_bypass(p, obs, own, pair)) {
    p.peer = B->troop;
    pair.answer(p, obs, own, *B, motion, yield_room_, rules);
    return true;
  }
  p.peer = a->priority;
  const GroupInfo* P = sample_of(a->priority);
  if (!P) return true;  // hold: nothing to steer by this tick
  // A troop on standby already inside the priority troop's corridor, or too
  // close to stop short of it, cannot wait safely: it is made active too.
  // Once the priority troop is through against it, a troop reunites and
  // waits with the others until the cluster is arbitrated again.
  const bool through = decision_cleared(*P, own, a->active == troop_->id && a->follows, rp, r);
  // (Not one that stands past the end of the priority troop's travel.)
  const bool made_active =
      !through && a->active != troop_->id && !beyond_travel(own, *P, r, rp.clearance) &&
      (made_active_epoch_ == a->epoch || cannot_wait(own, *P, r, rp.clearance));
  if (!through && (a->active == troop_->id || made_active)) {
    // The two-troop method against the priority troop, priority forced.
    if (fresh_decision || (made_active && made_active_epoch_ != a->epoch)) {
      made_active_epoch_ = made_active ? a->epoch : 0;
      p.alpha = meeting_angle(*P, own);
      p.f_self = priority_score(own, speed_ceiling(0, scenario_.drive), scenario_.energy.e0, {});
      p.f_peer = priority_score(*P, speed_ceiling(0, scenario_.drive), scenario_.energy.e0, {});
      pair.latch_follows(a->follows);
      const Resolution res = resolution_of(*P, own, p.alpha, r, rp.clearance);
      p.maneuver = res == Resolution::yield    ? Maneuver::yield
                   : res == Resolution::follow ? Maneuver::follow
                                               : Maneuver::none;
      p.speed_cap = -1;
    }
    pair.answer(p, obs, own, *P, motion, yield_room_, rules);
    return true;
  }
  // On standby: halt in formation short of the priority troop's corridor and
  // of the active troop's, or keep behind them in the same direction.
  if (p.mode == TroopMode::bifurcation) p.mode = TroopMode::unification;
  p.maneuver = Maneuver::yield;
  double cap = -1;
  const auto hold_for = [&](const GroupInfo& q) {
    const double alpha = meeting_angle(q, own);
    double c = -1;
    if (resolution_of(q, own, alpha, r, rp.clearance) == Resolution::follow) {
      c = follow_speed_cap(scenario_, *troop_, own, q, rp);
    } else {
      // Outside the room left for the lobes already: it halts where it is,
      // rather than close in on the crossing, where the next troop to go
      // would need the room.
      c = yield_cap(scenario_, *troop_, obs.troop, q, true, yield_room_);
    }
    if (c >= 0) cap = cap < 0 ? c : std::min(cap, c);
  };
  hold_for(*P);
  if (const GroupInfo* A = a->active ? sample_of(a->active) : nullptr) hold_for(*A);
  p.speed_cap = cap;
  return true;
}

// The troop this one is half-way round, while that bypass has not cleared.
const GroupInfo* ClusterRole::unfinished_bypass(const LocalInfo& p, const Observation& obs,
                                                const GroupInfo& own,
                                                const PairDecision& pair) const {
  if (p.mode != TroopMode::bifurcation || pair.bypass_around() == 0) return nullptr;
  for (const GroupInfo& g : obs.groups_prev)
    if (g.troop == pair.bypass_around())
      return decision_cleared(g, own, false, risk_params(scenario_), scenario_.drive.body_radius)
                 ? nullptr
                 : &g;
  return nullptr;
}

}  // namespace shoal
