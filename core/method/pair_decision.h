#pragma once
#include <cstdint>
#include <map>
#include <vector>

#include "method/cluster_order.h"
#include "method/messages.h"
#include "method/strategy.h"
#include "scenario/scenario.h"

namespace shoal {

struct Observation;
class TroopMotion;

/// The two-troop decision (docs/method.md "Virtual circles and
/// risk", "Priority", "Who decides" and "Risk"): a leader raises a risk against the first fresh
/// peer sample, decides priority (or inherits the peer's decision), latches how
/// the non-priority troop answers, clears the risk, and, as that troop, plans
/// and paces its answer (bypass, yield, follow). Remembers the decisions that
/// cleared and the troop its bypass goes round.
class PairDecision {
 public:
  PairDecision(const Scenario& s, const TroopSpec& t);

  /// Raises, inherits or clears the risk of plan p on the pair stamped k - 1
  /// (`own`: the leader's GroupInfo(k-1); troops `arbiter` binds are left to
  /// it). Returns the peer to answer this tick, or null.
  const GroupInfo* decide(LocalInfo& p, const Observation& obs, const GroupInfo& own,
                          const Arbiter* arbiter, const StrategyRules& rules);
  /// How the troop answers `peer` this tick (the priority troop: not at all).
  void answer(LocalInfo& p, const Observation& obs, const GroupInfo& own, const GroupInfo& peer,
              TroopMotion& motion, const StrategyRules& rules);
  /// A risk is over: the troop goes back to its own way (a bypass to its reunion).
  static void clear_risk(LocalInfo& p);

  /// A cluster's decision `epoch`, with `priority` its priority troop, is
  /// through: remembered as a cleared decision.
  void cluster_cleared(std::uint64_t epoch, TroopId priority);

  /// The priority troop this troop last yielded to, its decision cleared
  /// (0: its last cleared decision was no yield): it crosses behind that
  /// troop at its bypass speed (method/crossing_speed.h).
  TroopId released_from() const { return released_from_; }

 private:
  bool still_passed(const GroupInfo& own, const GroupInfo& peer) const;

  const Scenario& scenario_;
  const TroopSpec* troop_;
  std::uint64_t cleared_epoch_ = 0;  ///< the last decision whose risk cleared
  std::map<TroopId, TroopId>
      cleared_priority_;       ///< peer -> priority troop of the last cleared decision
  bool follows_ = false;       ///< the latched decision: N follows P (clears by geometry only)
  TroopId bypass_around_ = 0;  ///< the troop the current bypass goes around
  TroopId released_from_ = 0;  ///< released_from()
};

}  // namespace shoal
