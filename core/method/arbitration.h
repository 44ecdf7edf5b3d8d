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

/// One cluster's order as the coordinator publishes it (docs/method.md
/// "Order"): rank 1 is the priority troop, rank 2 the active one, ranks 3 on
/// the standby list, in rank order. Every troop of it plans against the
/// claims of the troops ranked above it.
struct Arbitration {
  std::uint32_t cluster = 0;  ///< the smallest troop id among its members when it formed
  std::uint64_t epoch = 0;    ///< the samples' tick it formed at + 1 (as two-troop decisions)
  Tick tick = 0;              ///< the tick of the samples it formed at
  TroopId priority = 0;
  TroopId active = 0;
  std::vector<TroopId> standby;  ///< ranks 3 on, in rank order
  /// Kept on the wire for older readers: the ranked plan has no latched follower.
  bool follows = false;

  /// Every troop it binds, ascending.
  std::vector<TroopId> members() const;
  /// Every troop it binds, rank 1 first.
  std::vector<TroopId> order() const;
  bool operator==(const Arbitration&) const = default;
};

struct ArbiterParams {
  RiskParams risk;
  double v_ceiling = 0.129;  ///< V_m, the speed term's normaliser
  double e0 = 18000;         ///< J, one robot's battery
  PriorityWeights weights;
  double body_radius = 0.037;
};
/// The one set of parameters the coordinator and every leader's fallback use.
ArbiterParams arbiter_params(const Scenario& s);
/// Whether troop t published GroupInfo(k): its leader at k (its first robot
/// not lost as RobotState(k) said) acted at k. `lost_at`: each lost robot's
/// tick of loss; `silent`: those lost for silence, whose RobotState of that
/// tick still said live (a leader lost so led nobody at that tick: its
/// successor leads from the next). Waiting for a sample nobody published
/// would lose every leader in turn.
bool published_at(const TroopSpec& t, const std::map<RobotId, Tick>& lost_at,
                  const std::set<RobotId>& silent, Tick k);
/// The troops that published their samples of tick k (published_at), in
/// scenario order: the coordinator's live troops.
std::vector<TroopId> live_troops(const Scenario& s, const std::map<RobotId, Tick>& lost_at, Tick k,
                                 const std::set<RobotId>& silent = {});

}  // namespace shoal
