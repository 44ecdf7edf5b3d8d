#pragma once
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "method/arbitration.h"
#include "method/cluster_role.h"
#include "method/commitment.h"
#include "method/messages.h"
#include "method/motion.h"
#include "method/pair_decision.h"
#include "method/reunion.h"
#include "method/strategy.h"
#include "scenario/scenario.h"

namespace shoal {

/// Everything one robot's brain may use at tick k, every item tick-stamped
/// (docs/architecture.md "One tick"), so a lockstep run is a pure
/// function of the scenario.
struct Observation {
  Tick tick = 0;
  std::vector<RobotState> troop;        ///< own troop at k, in the troop's robot order
  std::optional<LocalInfo> local_prev;  ///< own troop's LocalInfo(k-1), when required
  std::vector<GroupInfo> groups_prev;   ///< GroupInfo(k-1) of the other live leaders, by troop id
  /// A new leader's first tick: the last GroupInfo its predecessor published
  /// (of k-1 unless it fell silent first), whose echo it goes on from.
  std::optional<GroupInfo> own_prev;
  /// A live coordinator's Arbitrations answering the samples of k-1 (all it
  /// published for that stamp): a leader obeys the one that binds its troop
  /// rather than its own fallback's.
  std::optional<std::vector<Arbitration>> arbitrations_prev;
  /// The robots lost by k (RunStatus(k)), where they stand. A lost robot
  /// stops there for good, an obstacle to route round.
  std::vector<std::pair<RobotId, Vec2>> wrecks;
};

/// What one robot does at tick k: its wheel command and, when it leads, the
/// messages its troop and the other leaders get.
struct Decision {
  WheelCommand command;
  std::optional<LocalInfo> local;
  std::optional<GroupInfo> group;
};

/// The inputs a robot must wait for before step() at tick k (lockstep).
struct Needs {
  bool operator==(const Needs&) const = default;
  bool leads = false;
  bool local_prev = false;   ///< own troop's LocalInfo(k-1)
  bool groups_prev = false;  ///< GroupInfo(k-1) of every other live leader
  /// The troop's leader is another than at this robot's last tick. Its
  /// predecessor's LocalInfo(k-1) (and, for the new leader, GroupInfo(k-1))
  /// are waited for only if the troop published at k-1: one that fell silent
  /// first sent nothing, and the newest held stand in.
  bool succession = false;
  bool own_prev = false;  ///< the new leader: its troop's GroupInfo(k-1)
};

/// One robot's controller: a pure state machine, the same object in an agent
/// process and in-process. Every robot acts at tick k on its troop's plan of
/// k - 1 (the leader's LocalInfo; the leader its own), so a decision reaches
/// the whole troop at the same tick. The troop's leader (the first robot not
/// lost) also runs the troop's side of the method: risk, priority, the
/// bypass, unification (docs/method.md "The laws"), and publishes the plan.
/// The brain wires its parts: the strategy's rules, the two-troop decision,
/// the cluster role, the troop's motion and its reunion.
class TroopBrain {
 public:
  TroopBrain(const Scenario& s, RobotId self);

  RobotId self() const { return self_; }
  TroopId troop() const { return troop_->id; }
  /// The troop's robot ids, in order (the order Observation::troop must follow).
  const std::vector<RobotId>& troop_robots() const { return troop_->robots; }

  /// What step() at tick k needs, given the troop's states at k.
  Needs needs(Tick k, const std::vector<RobotState>& troop) const;
  /// The same, given the index of the troop's first robot not lost at k.
  Needs needs(Tick k, std::size_t leader) const;
  Decision step(const Observation& obs);

  /// As a leader with more than two troops in the run: the arbitrations its
  /// own Arbiter holds in force after the last step (null otherwise).
  const std::vector<Arbitration>* arbitrations() const {
    return cluster_.arbiter() ? &cluster_.arbiter()->current() : nullptr;
  }

 private:
  std::size_t leader_index(const std::vector<RobotState>& troop) const;
  /// `speed`: the fastest the troop's commitment lets the robot drive at k
  /// (m/s; 0: it stands still; < 0: no limit but the drive's).
  WheelCommand finish(const Twist& desired, const RobotState& me, Tick k, double speed) const;
  /// The troop's commitment at this tick (method/commitment.h), its robots
  /// driving at k at up to `speed` (as for finish).
  Commitment commitment(const Observation& obs, double speed) const;
  LocalInfo coordinate(const Observation& obs, const Twist& applied);
  void decide(LocalInfo& p, const Observation& obs);
  GroupInfo group_info(const Observation& obs, const Twist& u, const LocalInfo& p) const;

  const Scenario& scenario_;
  const TroopSpec* troop_ = nullptr;
  RobotId self_;
  std::size_t index_;                   ///< own index in the troop
  LocalInfo plan_;                      ///< the plan this robot acts on at its next tick
  std::optional<GroupInfo> own_group_;  ///< as leader: its GroupInfo(k-1)
  std::optional<std::size_t> prev_leader_;
  std::shared_ptr<const StrategyRules> rules_;
  TroopMotion motion_;
  Reunion reunion_;
  PairDecision pair_;
  ClusterRole cluster_;
};

}  // namespace shoal
