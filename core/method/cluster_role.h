#pragma once
#include <cstdint>
#include <optional>

#include "method/claim_planner.h"
#include "method/cluster_order.h"
#include "method/messages.h"
#include "method/strategy.h"
#include "scenario/scenario.h"

namespace shoal {

struct Observation;
class PairDecision;
class TroopMotion;

/// More than two troops in the run (docs/method.md "Order" and "Plan"): the
/// leader runs its own Arbiter as the coordinator's fallback (a live
/// coordinator's order stands over it). Ranked first in its cluster, the troop
/// goes on; ranked lower, it plans against the claims of the troops above it
/// (plan_below) and takes the option that arrives first; a bypass once begun
/// is finished first. A cluster that dissolves is a cleared decision.
class ClusterRole {
 public:
  ClusterRole(const Scenario& s, const TroopSpec& t);

  /// Obeys the order in force for the troop (plan p, `own` its GroupInfo(k-1)):
  /// returns whether the troop is in a cluster (then no two-troop decision runs).
  bool obey(LocalInfo& p, const Observation& obs, const GroupInfo& own, PairDecision& pair,
            TroopMotion& motion, const StrategyRules& rules);

  /// A successor's first tick as leader: the troop's rank, option and every
  /// cluster's order as its predecessor held them (`echo`: the last
  /// GroupInfo it published), so the troop goes on with the same plan and
  /// its fallback agrees with every other leader's.
  void take_over(const GroupInfo& echo, const StrategyRules& rules);

  /// This leader's Arbiter (null before it has one: two troops, or a baseline).
  const Arbiter* arbiter() const { return arbiter_ ? &*arbiter_ : nullptr; }
  /// Whether the troop obeys a cluster's order (not a two-troop decision).
  bool obeys() const { return obeyed_epoch_ != 0; }
  /// The plan taken at the last tick, ranked below others in a cluster.
  const PlanChoice& choice() const { return choice_; }
  /// The troop's rank in its cluster at the last tick (0: in none).
  std::uint32_t rank() const { return rank_; }

 private:
  /// obey's order and plan; returns whether the troop is in a cluster.
  bool follow_order(LocalInfo& p, const Observation& obs, const GroupInfo& own, PairDecision& pair,
                    const TroopMotion& motion);
  PlanInput plan_input(const Observation& obs, const TroopMotion& motion) const;

  const Scenario& scenario_;
  const TroopSpec* troop_;
  std::optional<Arbiter> arbiter_;
  std::uint64_t obeyed_epoch_ = 0;
  TroopId obeyed_priority_ = 0;
  PlanChoice choice_;  ///< the plan taken at the last tick in a cluster
  std::uint32_t rank_ = 0;
};

}  // namespace shoal
