#pragma once
#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "world/world.h"

namespace shoal {

/// Formation error of each troop, tick by tick: for every live follower, the
/// distance from its control point to where SBC wants it behind the troop's
/// current leader. The report's formation_rms is taken over the cruise window:
/// from the tick the leader first reaches cruise speed to the last tick it
/// holds it, before it slows for the target, and only while the troop holds
/// its formation (not while it is split by a bypass or reuniting).
class FormationTracker {
 public:
  explicit FormationTracker(const Scenario& s);
  void record(const World& w);

  /// Says whether troop t held its formation at tick k (not split by a bypass,
  /// not reuniting); samples where it did not count for nothing. Empty: always.
  using InFormation = std::function<bool(TroopId, Tick)>;

  struct Window {
    Tick from = 0, to = 0;
  };
  std::optional<Window> cruise_window(TroopId t) const;
  /// RMS (m) over the troop's cruise window; nullopt without a window or followers.
  std::optional<double> rms(TroopId t, const InFormation& held = {}) const;
  /// RMS over every troop's cruise window together.
  std::optional<double> rms_all(const InFormation& held = {}) const;

 private:
  struct Sample {
    Tick tick;
    double leader_v;
    double sum_sq;
    std::size_t n;
  };
  const Scenario& s_;
  std::map<TroopId, std::vector<Vec2>> axles_;  ///< each troop's formation_axles, once
  std::map<TroopId, std::vector<Sample>> samples_;
};

}  // namespace shoal
