#pragma once
#include <algorithm>
#include <map>
#include <optional>
#include <vector>

#include "method/messages.h"
#include "method/strategy.h"
#include "scenario/scenario.h"

namespace shoal {

struct Observation;

/// Unification (docs/method.md "Proximity sets and reunion", "Unification"): the leader splits
/// its troop into proximity sets, gives each set a leader and each robot its role, routes sets
/// round parked troops and holds those whose way to their slot crosses a moving troop's corridor.
/// Remembers each robot's last way round.
class Reunion {
 public:
  Reunion(const Scenario& s, const TroopSpec& t);

  /// The troop's plan in unification at this tick, `l0` its leader's index;
  /// one troop again: back to `reaching`.
  void unify(LocalInfo& p, const Observation& obs, std::size_t l0, const StrategyRules& rules);

 private:
  void route_round_parked(LocalInfo& p, const Observation& obs, const std::vector<int>& sets,
                          std::size_t l0);
  void hold_short_of(LocalInfo& p, const Observation& obs, std::size_t l0) const;
  std::size_t steers_alone(const Assignment& a, const std::vector<RobotState>& troop,
                           std::size_t l0) const;
  Vec2 slot_of(const std::vector<RobotState>& troop, std::size_t l0, std::size_t i) const;

  const Scenario& scenario_;
  const TroopSpec* troop_;
  std::vector<Vec2> axles_;  ///< formation_axles, once: slot_of is asked per robot per tick
  // Reuniting round a parked troop: each robot's last plan, by robot.
  struct Memo {
    bool valid = false;
    Vec2 from = Vec2::Zero(), to = Vec2::Zero();
    std::size_t parked = 0;
    double hard = 0;
    std::optional<Vec2> via;
  };
  std::map<RobotId, Memo> memo_;
};

/// rad: the most a reuniting robot heads off its troop's route.
inline constexpr double kMaxReunionTurn = 1.0471975511965976;  // 60 degrees
/// Of its cruise speed, or of its anchor's speed when that is lower, how
/// fast a robot whose slot is behind it drives: its slot catches it up.
inline constexpr double kAbreastSpeedShare = 0.5;

/// Where a reuniting robot at `at` steers for its slot at `slot`, when not
/// straight at it: turned more than kMaxReunionTurn off the troop's route
/// (unit `route`), or round, it would drive against its troop and across its
/// troop-mates' ways. It closes the slot's lateral offset along a line
/// kMaxReunionTurn off the route instead, and when the slot is behind it,
/// slowly (kAbreastSpeedShare), so that the slot comes up to it. nullopt when
/// the slot lies within kMaxReunionTurn of the route ahead (the formation
/// law steers for it).
struct ReunionAim {
  Vec2 point = Vec2::Zero();
  bool slot_behind = false;
  /// How fast it drives there: up to v_max closing on a slot ahead, slowly
  /// waiting for one behind (kAbreastSpeedShare of cruise, or of the speed of
  /// the anchor the slot hangs off, `anchor_speed`, when that is lower: a
  /// robot that drove on at half cruise while its anchor stood, held up,
  /// drove past its goal and on for good).
  double speed(double cruise, double v_max, double anchor_speed) const {
    return slot_behind ? kAbreastSpeedShare * std::clamp(anchor_speed, 0.0, cruise) : v_max;
  }
};
std::optional<ReunionAim> reunion_aim(const Vec2& at, const Vec2& slot, const Vec2& route);

}  // namespace shoal
