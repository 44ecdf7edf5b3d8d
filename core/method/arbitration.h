#pragma once
#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "method/messages.h"
#include "method/risk.h"
#include "scenario/scenario.h"

namespace shoal {

/// One risk cluster's decision when three or more troops meet (ALGORITHM.md
/// section 5): the priority troop goes on, the active troop avoids it with the
/// two-troop method, every other troop waits on standby.
struct Arbitration {
  std::uint32_t cluster = 0;  ///< the smallest troop id among its members when taken
  std::uint64_t epoch = 0;    ///< the samples' tick + 1 (as two-troop decisions)
  Tick tick = 0;              ///< the tick of the samples it was taken from
  TroopId priority = 0;
  TroopId active = 0;
  std::vector<TroopId> standby;  ///< ascending
  /// The active troop follows the priority troop (latched from the pair the
  /// arbitration was taken from: it changes how their risk clears).
  bool follows = false;

  /// Every troop it binds, ascending.
  std::vector<TroopId> members() const;
  bool operator==(const Arbitration&) const = default;
};

/// The connected components of the risk graph (an edge per pair whose risk is
/// raised) over one tick's samples: each component ascending, components in
/// the order of their smallest id. Singletons are components too.
std::vector<std::vector<TroopId>> risk_clusters(const std::vector<GroupInfo>& groups,
                                                const RiskParams& rp);

struct ArbiterParams {
  RiskParams risk;
  double v_ceiling = 0.129;  ///< V_m, the speed term's normaliser
  double e0 = 18000;         ///< J, one robot's battery
  PriorityWeights weights;
  double body_radius = 0.037;
};
/// The one set of parameters the coordinator and every leader's fallback use.
ArbiterParams arbiter_params(const Scenario& s);
/// The troops with a robot not lost at tick k (`lost_at`: each lost robot's
/// tick of loss), in scenario order: the coordinator's live troops.
std::vector<TroopId> live_troops(const Scenario& s, const std::map<RobotId, Tick>& lost_at, Tick k);

/// The order of a cluster: `keeps_priority` first (the priority troop of a
/// decision that has just cleared, still in the cluster: it goes on as it
/// did; 0 for none), then troops that have arrived (they cannot move aside),
/// then a troop another member is half-way round by their two-troop decision
/// (and not itself half-way round one), then troops standing on another
/// not-arrived member's target (`stands_on_target`: the other could not end
/// before they go), then by f descending, ties to the lower id. The first is
/// the priority troop; of those after it still moving and not already
/// through against it (`through`: pairs (priority, other) whose decision
/// cleared), the first in formation that cannot wait for it, else the first,
/// is the active troop; the rest are on standby.
Arbitration arbitrate(const std::vector<const GroupInfo*>& cluster, Tick tick,
                      const ArbiterParams& p, TroopId keeps_priority = 0,
                      const std::set<std::pair<TroopId, TroopId>>& through = {});

/// The arbitration of every cluster of three or more troops, carried from tick
/// to tick: the coordinator runs one, and so does every leader as its fallback,
/// on the same tick-stamped samples, so that they agree. A decision is latched
/// until the risk between its priority and active troops clears (by the
/// two-troop rule); then the cluster's remaining troops are arbitrated anew,
/// the priority troop keeping priority while it is still in the cluster.
/// Troops that join a decision in force wait on standby, but one in formation
/// that cannot wait takes the active troop's place, once, while that one can
/// still wait and has not begun to go round (the decision keeps its epoch).
class Arbiter {
 public:
  explicit Arbiter(ArbiterParams p) : p_(p) {}

  /// Steps on the samples stamped `stamp` of every live troop (`live`: their
  /// ids). Returns false and changes nothing (hold) when a live troop's sample
  /// for that tick is missing.
  bool update(Tick stamp, const std::vector<GroupInfo>& groups, const std::vector<TroopId>& live);

  /// Takes over decisions taken elsewhere (a restarted coordinator, or a
  /// leader whose coordinator was lost): the last ones it heard.
  void inherit(std::vector<Arbitration> in_force) { current_ = std::move(in_force); }
  /// Takes one cluster's decision from a live coordinator, in place of its own
  /// for that cluster (they agree unless the coordinator knows more history).
  void adopt(const Arbitration& a);

  const std::vector<Arbitration>& current() const { return current_; }
  /// The arbitration that binds troop t, if any.
  const Arbitration* of(TroopId t) const;

 private:
  void hand_over_active(Arbitration& a, const std::map<TroopId, const GroupInfo*>& at);

  ArbiterParams p_;
  std::vector<Arbitration> current_;
  /// (priority, active) of decisions that cleared, while the first stays past
  /// the second: no new risk between them.
  std::set<std::pair<TroopId, TroopId>> through_;
  /// (epoch, priority troop) of decisions in force whose active troop has
  /// been handed over once already.
  std::set<std::pair<std::uint64_t, TroopId>> handed_over_;
};

}  // namespace shoal
