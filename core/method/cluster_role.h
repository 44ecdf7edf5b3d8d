#pragma once
#include <cstdint>
#include <map>
#include <optional>

#include "method/arbitration.h"
#include "method/messages.h"
#include "method/strategy.h"
#include "scenario/scenario.h"

namespace shoal {

struct Observation;
class PairDecision;
class TroopMotion;

/// More than two troops in one risk cluster (ALGORITHM.md section 5,
/// docs/algorithm.md "More than two troops"): the leader runs its own Arbiter
/// as the coordinator's fallback (a live coordinator's word stands over it)
/// and obeys the Arbitration that binds its troop: as the priority troop, as
/// the active one (or a standby made active, that cannot wait), or on standby;
/// a decision handed over keeps its epoch, one that ends is a cleared decision.
class ClusterRole {
 public:
  ClusterRole(const Scenario& s, const TroopSpec& t);

  /// Obeys the arbitration in force for the troop (plan p, `own` its
  /// GroupInfo(k-1)); returns whether the cluster decided, else the two-troop
  /// decision goes on.
  bool obey(LocalInfo& p, const Observation& obs, const GroupInfo& own, PairDecision& pair,
            TroopMotion& motion, const StrategyRules& rules);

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
  TroopId obeyed_active_ = 0;
  std::uint64_t made_active_epoch_ = 0;  ///< on standby, but made active (cannot wait)
  double yield_room_ = 0;                ///< m kept beyond a corridor's clearance, in a cluster
  std::map<TroopId, double> formation_radius_;  ///< more than two troops: each formation's radius
};

}  // namespace shoal
