#pragma once
#include <cstdint>
#include <map>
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

  /// Obeys the arbitration in force for the troop (plan p, `own` its
  /// GroupInfo(k-1)); returns whether the cluster decided, else the two-troop
  /// decision goes on.
  bool obey(LocalInfo& p, const Observation& obs, const GroupInfo& own, PairDecision& pair,
            TroopMotion& motion, const StrategyRules& rules);

  /// The plan taken at the last tick in a cluster.
  const PlanChoice& choice() const { return choice_; }
  /// The claim the troop publishes in place of its motion's, when it has one
  /// (going round a troop, its lobes not yet split).
  const std::optional<Claim>& room_claim() const { return room_claim_; }
  /// This leader's Arbiter (null before it has one: two troops, or a baseline).
  const Arbiter* arbiter() const { return arbiter_ ? &*arbiter_ : nullptr; }
  /// Whether the troop obeys a cluster's arbitration (not a two-troop decision).
  bool obeys() const { return obeyed_epoch_ != 0; }
  /// m kept beyond a corridor's clearance, in a cluster.
  double yield_room() const { return yield_room_; }

 private:
  const GroupInfo* unfinished_bypass(const LocalInfo& p, const Observation& obs,
                                     const GroupInfo& own, const PairDecision& pair) const;

  const Scenario& scenario_;
  const TroopSpec* troop_;
  std::optional<Arbiter> arbiter_;
  std::uint64_t obeyed_epoch_ = 0;
  TroopId obeyed_priority_ = 0;
  PlanChoice choice_;  ///< the plan taken at the last tick in a cluster
  std::optional<Claim> room_claim_;  ///< going round a troop, not yet split: the lobes' room
  double yield_room_ = 0;                ///< m kept beyond a corridor's clearance, in a cluster
  std::map<TroopId, double> formation_radius_;  ///< more than two troops: each formation's radius
};

}  // namespace shoal
