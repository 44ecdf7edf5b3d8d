#include "method/strategy.h"

#include "control/clearance.h"

namespace shoal {
namespace {

// The paper's method: priority troop, Lorenz bypass, reunification.
class LorenzRules final : public StrategyRules {
 public:
  bool arbitrates_clusters() const override { return true; }
  bool parks_among_parked() const override { return true; }
  bool clears_on_parking() const override { return true; }
  Maneuver latched_answer(Resolution res) const override {
    if (res == Resolution::yield) return Maneuver::yield;
    if (res == Resolution::follow) return Maneuver::follow;
    return Maneuver::none;
  }
  bool answers_alone(LocalInfo&, const GroupInfo&, const GroupInfo&, double) const override {
    return false;
  }
};

// Formation and local avoidance only: the risk is decided, and nobody moves aside.
class NoneRules : public StrategyRules {
 public:
  bool arbitrates_clusters() const override { return false; }
  bool parks_among_parked() const override { return false; }
  bool clears_on_parking() const override { return false; }
  Maneuver latched_answer(Resolution) const override { return Maneuver::none; }
  bool answers_alone(LocalInfo&, const GroupInfo&, const GroupInfo&, double) const override {
    return true;
  }
};

// Both troops shift to their right while the risk lasts.
class KeepRightRules final : public NoneRules {
 public:
  bool answers_alone(LocalInfo& p, const GroupInfo& own, const GroupInfo& peer,
                     double r) const override {
    const double clearance = shoal::clearance(r);
    p.maneuver = Maneuver::keep_right;
    p.route_shift = -(own.hull_radius + peer.hull_radius + 2 * r + clearance) / 2;
    return true;
  }
};

}  // namespace

std::shared_ptr<const StrategyRules> make_strategy_rules(Strategy s) {
  switch (s) {
    case Strategy::none:
      return std::make_shared<NoneRules>();
    case Strategy::keep_right:
      return std::make_shared<KeepRightRules>();
    case Strategy::lorenz:
      break;
  }
  return std::make_shared<LorenzRules>();
}

}  // namespace shoal
