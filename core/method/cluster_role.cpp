#include "method/cluster_role.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "control/drive.h"
#include "method/claim_planner.h"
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
  room_claim_.reset();
  if (!arbiter_) arbiter_.emplace(claim_params(scenario_), arbiter_params(scenario_));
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
  const std::vector<TroopId> order = a->order();
  const std::size_t rank =
      static_cast<std::size_t>(std::find(order.begin(), order.end(), troop_->id) - order.begin()) + 1;
  const bool fresh_order = obeyed_epoch_ != a->epoch;
  obeyed_epoch_ = a->epoch;
  obeyed_priority_ = a->priority;
  p.risk = true;
  p.epoch = a->epoch;
  const double r = scenario_.drive.body_radius;
  const RiskParams rp = risk_params(scenario_);
  // Room for the lobes of a bypass: a troop that waits keeps the widest other
  // member's formation (plus clearance) farther back than a corridor's edge,
  // so that nobody's lobe comes down on it. (The formation from the scenario,
  // not the current hull: a hull spread by a bypass would move the line past
  // a troop already waiting.)
  yield_room_ = 0;
  for (TroopId t : order)
    if (t != troop_->id)
      if (auto f = formation_radius_.find(t); f != formation_radius_.end())
        yield_room_ = std::max(yield_room_, 2 * f->second + rp.clearance);
  if (rank == 1) {
    // First in its cluster, a troop goes on; half-way round a troop, it
    // finishes that bypass (the troops below plan against its lobes' claims).
    choice_ = {PlanOption::go_on, -1, 0};
    if (const GroupInfo* B = unfinished_bypass(p, obs, own, pair)) {
      p.priority = false;
      p.peer = B->troop;
      pair.answer(p, obs, own, *B, motion, yield_room_, rules);
      return true;
    }
    p.priority = true;
    p.peer = a->active;
    p.maneuver = Maneuver::none;
    p.speed_cap = -1;
    if (p.mode == TroopMode::bifurcation) p.mode = TroopMode::unification;
    return true;
  }
  p.priority = false;
  if (p.mode == TroopMode::arrived) {
    // An arrived troop stands where it ends, whatever its rank: the others go round it.
    p.peer = a->priority;
    p.maneuver = Maneuver::none;
    p.speed_cap = -1;
    return true;
  }
  // Half-way round a troop, a troop finishes that bypass before it plans
  // anew: its lobes cannot come back across that troop's corridor.
  if (const GroupInfo* B = unfinished_bypass(p, obs, own, pair)) {
    p.peer = B->troop;
    pair.answer(p, obs, own, *B, motion, yield_room_, rules);
    return true;
  }
  std::vector<const GroupInfo*> above, below;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const GroupInfo* g = sample_of(order[i]);
    if (!g) {
      if (i + 1 < rank) return true;  // hold: a higher troop's claim is missing this tick
      continue;
    }
    (i + 1 < rank ? above : below).push_back(g);
  }
  const RobotState* me = &obs.troop.front();
  for (const RobotState& x : obs.troop)
    if (!x.lost) {
      me = &x;
      break;
    }
  PlanInput in;
  in.k = obs.tick;
  for (const RobotState& x : obs.troop)
    if (!x.lost) in.centres.push_back(x.pose.position());
  in.way = motion.way_ahead(*me);
  in.cruise = troop_->cruise_speed;
  const ClaimParams cp = claim_params(scenario_);
  // A bypass chosen holds until its risk clears (the two-troop rule), split
  // or not; until the lobes split, the troop claims the room they may take.
  if (choice_.option == PlanOption::bypass && !fresh_order)
    if (const GroupInfo* B = sample_of(choice_.against))
      if (!decision_cleared(*B, own, false, rp, r)) {
        pair.answer(p, obs, own, *B, motion, yield_room_, rules);
        if (p.mode != TroopMode::bifurcation) room_claim_ = round_claim(in, *B, cp);
        return true;
      }
  const double previous = choice_.option == PlanOption::slow_down ? choice_.speed_cap
                          : choice_.option == PlanOption::wait    ? 0.0
                                                                  : -1.0;
  PlanChoice c = plan_below(in, own, above, below, previous, cp);
  const GroupInfo* B = c.against ? sample_of(c.against) : nullptr;
  const bool fresh = fresh_order || c.option != choice_.option || c.against != choice_.against;
  if (fresh && std::getenv("SHOAL_TRACE_PLAN"))
    std::fprintf(stderr, "k %lu troop %u rank %zu %s cap %.3f against %u mode %d\n",
                 (unsigned long)obs.tick, troop_->id, rank, to_string(c.option), c.speed_cap,
                 c.against, (int)p.mode);
  choice_ = c;
  if (p.mode == TroopMode::bifurcation) p.mode = TroopMode::unification;
  switch (c.option) {
    case PlanOption::go_on:
    case PlanOption::slow_down:
    case PlanOption::cannot_wait:
      p.peer = c.against;
      p.maneuver = Maneuver::none;
      p.speed_cap = c.speed_cap;
      return true;
    case PlanOption::bypass: {
      p.peer = c.against;
      if (fresh) {
        p.alpha = meeting_angle(*B, own);
        p.f_self = priority_score(own, speed_ceiling(0, scenario_.drive), scenario_.energy.e0, {});
        p.f_peer = priority_score(*B, speed_ceiling(0, scenario_.drive), scenario_.energy.e0, {});
        const Resolution res = resolution_of(*B, own, p.alpha, r, rp.clearance);
        pair.latch_follows(res == Resolution::follow);
        p.maneuver = res == Resolution::follow ? Maneuver::follow : Maneuver::none;
        p.speed_cap = -1;
      }
      pair.answer(p, obs, own, *B, motion, yield_room_, rules);
      if (p.mode != TroopMode::bifurcation) room_claim_ = round_claim(in, *B, cp);
      return true;
    }
    case PlanOption::wait: break;
  }
  // Wait: halt where it stands, clear of every higher troop's claim (its
  // claim is then its robots at rest; a troop whose way it stands on goes
  // round it).
  p.peer = c.against;
  p.maneuver = Maneuver::yield;
  p.speed_cap = 0;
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
