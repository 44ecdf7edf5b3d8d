#pragma once
#include <memory>

#include "method/messages.h"
#include "method/troop_plan.h"
#include "scenario/scenario.h"

namespace shoal {

/// How a troop answers a congestion risk, chosen once from the scenario's
/// Strategy (scenario/scenario.h): the method (`lorenz`) or a baseline
/// (`none`, `keep-right`). Each question is one place where the rules differ;
/// the baselines keep to formation and local avoidance wherever the method
/// does more.
class StrategyRules {
 public:
  virtual ~StrategyRules() = default;

  /// More than two troops: risk clusters are arbitrated (priority, active,
  /// standby), troops parked on the way are gone round, and reuniting sets
  /// steer round parked troops and hold short of a moving one.
  virtual bool arbitrates_clusters() const = 0;
  /// Beside a parked troop whose robots it is to park among, a troop parks
  /// robot by robot rather than decide a risk.
  virtual bool parks_among_parked() const = 0;
  /// A decision also clears once one troop has parked out of the other's way
  /// (decision_cleared's `parks`).
  virtual bool clears_on_parking() const = 0;
  /// The answer the non-priority troop latches at the decision, given how it
  /// resolves (the method: yield or follow; a bypass is planned later).
  virtual Maneuver latched_answer(Resolution res) const = 0;
  /// The strategy's whole answer to the risk of `peer`, every tick of the
  /// risk; false: the method's own answer (bypass, yield, follow) applies.
  virtual bool answers_alone(LocalInfo& p, const GroupInfo& own, const GroupInfo& peer,
                             double body_radius) const = 0;
};

/// The rules of one strategy (stateless: one object may serve many brains).
std::shared_ptr<const StrategyRules> make_strategy_rules(Strategy s);

}  // namespace shoal
