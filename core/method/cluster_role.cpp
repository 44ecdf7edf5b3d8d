#include "method/cluster_role.h"

#include <algorithm>

#include "method/motion.h"
#include "method/pair_decision.h"
#include "method/troop_brain.h"
#include "method/troop_plan.h"

namespace shoal {

ClusterRole::ClusterRole(const Scenario& s, const TroopSpec& t) : scenario_(s), troop_(&t) {}

// Every leader runs the same Arbiter on the same samples stamped k - 1 (the
// coordinator's rule, as its fallback), so they agree on every cluster's order.
bool ClusterRole::obey(LocalInfo& p, const Observation& obs, const GroupInfo& own,
                       PairDecision& pair, TroopMotion& motion, const StrategyRules& rules) {
  if (!has_clusters(scenario_) || !rules.arbitrates_clusters()) return false;
  const bool in_cluster = follow_order(p, obs, own, pair, motion);
  // The leader goes to its make-way spot only while that is its plan.
  const bool making_way = in_cluster && rank_ > 1 && choice_.option == PlanOption::make_way &&
                          p.maneuver != Maneuver::park;
  motion.make_way(making_way ? std::optional<Vec2>(choice_.spot) : std::nullopt);
  return in_cluster;
}

void ClusterRole::take_over(const GroupInfo& echo, const StrategyRules& rules) {
  if (!has_clusters(scenario_) || !rules.arbitrates_clusters()) return;
  if (!arbiter_) arbiter_.emplace(claim_params(scenario_), arbiter_params(scenario_));
  arbiter_->take_over(echo.orders);
  rank_ = echo.plan_rank;
  choice_ = {echo.plan_option, echo.plan_speed_cap, echo.plan_against, echo.plan_spot};
  const Arbitration* a = arbiter_->of(troop_->id);
  obeyed_epoch_ = a ? a->epoch : 0;
  obeyed_priority_ = a ? a->priority : 0;
}

bool ClusterRole::follow_order(LocalInfo& p, const Observation& obs, const GroupInfo& own,
                               PairDecision& pair, const TroopMotion& motion) {
  if (!arbiter_) arbiter_.emplace(claim_params(scenario_), arbiter_params(scenario_));
  std::vector<const GroupInfo*> groups;
  for (const GroupInfo& g : obs.groups_prev) groups.push_back(&g);
  groups.push_back(&own);
  std::vector<TroopId> live;
  live.reserve(groups.size());
  for (const GroupInfo* g : groups) live.push_back(g->troop);
  // A sample of k - 1 missing (realtime): the orders in force hold.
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
  if (!a) {
    // In no cluster: the troop goes its own way (no two-troop decision runs
    // beside the clusters: they meet every other troop).
    if (obeyed_epoch_ != 0) {
      pair.cluster_cleared(p.epoch, obeyed_priority_);
      obeyed_epoch_ = 0;
      PairDecision::clear_risk(p);
    }
    choice_ = {};
    rank_ = 0;
    return false;
  }
  obeyed_epoch_ = a->epoch;
  obeyed_priority_ = a->priority;
  p.risk = true;
  p.epoch = a->epoch;
  const std::vector<TroopId> order = a->order();
  const auto at = std::find(order.begin(), order.end(), troop_->id);
  const std::size_t rank = static_cast<std::size_t>(at - order.begin()) + 1;
  rank_ = static_cast<std::uint32_t>(rank);
  p.priority = rank == 1;
  if (p.mode == TroopMode::bifurcation) p.mode = TroopMode::unification;
  // Beside a parked troop it must park among, its robots find their own way
  // in (the method's rule for two troops too).
  if (in_formation(p.mode))
    for (const GroupInfo& g : obs.groups_prev)
      if (must_park_among(own, g, risk_params(scenario_).clearance, scenario_.drive.body_radius)) {
        p.maneuver = Maneuver::park;
        p.peer = g.troop;
        p.speed_cap = -1;
        return true;
      }
  if (rank == 1 || p.mode == TroopMode::arrived) {
    // First in its cluster a troop goes on; arrived, it stands where it ends
    // whatever its rank. The others plan against it.
    choice_ = {};
    p.peer = rank == 1 ? a->active : a->priority;
    p.maneuver = Maneuver::none;
    p.speed_cap = -1;
    return true;
  }
  const auto sample_of = [&](TroopId t) -> const GroupInfo* {
    for (const GroupInfo& g : obs.groups_prev)
      if (g.troop == t) return &g;
    return nullptr;
  };
  std::vector<const GroupInfo*> above, below;
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i + 1 == rank) continue;
    const GroupInfo* g = sample_of(order[i]);
    if (!g) {
      if (i + 1 < rank) return true;  // hold: a higher troop's claim is missing this tick
      continue;
    }
    (i + 1 < rank ? above : below).push_back(g);
  }
  // Older clusters rank above this one when they merge: the troop keeps out
  // of their members' ways already.
  for (const Arbitration& c : arbiter_->current())
    if (std::make_pair(c.tick, c.cluster) < std::make_pair(a->tick, a->cluster))
      for (TroopId t : c.order())
        if (const GroupInfo* g = sample_of(t)) above.push_back(g);
  // The troops outside the cluster: making way keeps clear of their claims too.
  std::vector<const GroupInfo*> bystanders;
  for (const GroupInfo& g : obs.groups_prev)
    if (std::find(order.begin(), order.end(), g.troop) == order.end() &&
        std::find(above.begin(), above.end(), &g) == above.end())
      bystanders.push_back(&g);
  const PlanInput in = plan_input(obs, motion);
  // Back from making way, its own way is new space as after waiting.
  const double previous = choice_.option == PlanOption::go_on      ? -1.0
                          : choice_.option == PlanOption::make_way ? 0.0
                                                                   : choice_.speed_cap;
  const std::optional<Vec2> kept =
      choice_.option == PlanOption::make_way ? std::optional<Vec2>(choice_.spot) : std::nullopt;
  choice_ = plan_below(in, own, above, below, previous, claim_params(scenario_), bystanders, kept);
  p.peer = choice_.against;
  const bool yields = choice_.option == PlanOption::wait || choice_.option == PlanOption::make_way;
  p.maneuver = yields ? Maneuver::yield : Maneuver::none;
  p.speed_cap = choice_.speed_cap;
  return true;
}

PlanInput ClusterRole::plan_input(const Observation& obs, const TroopMotion& motion) const {
  PlanInput in;
  in.k = obs.tick;
  const RobotState* leader = nullptr;
  for (const RobotState& x : obs.troop)
    if (!x.lost) {
      in.centres.push_back(x.pose.position());
      if (!leader) leader = &x;
    }
  for (const auto& w : wrecks_in(obs)) in.wrecks.push_back(w.second);
  in.wreck_keep = wreck_keep(scenario_);
  if (leader) in.way = motion.way_on(*leader);
  in.cruise = troop_->cruise_speed;
  return in;
}

}  // namespace shoal
