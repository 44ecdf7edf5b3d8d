#pragma once
#include <memory>
#include <optional>
#include <vector>

#include "control/frenet.h"
#include "method/messages.h"
#include "scenario/scenario.h"

namespace shoal {

/// Everything one robot's brain may use at tick k, every item tick-stamped
/// (ARCHITECTURE.md "Ticks, start and loss"), so a lockstep run is a pure
/// function of the scenario.
struct Observation {
  Tick tick = 0;
  std::vector<RobotState> troop;        ///< own troop at k, in the troop's robot order
  std::optional<LocalInfo> local_prev;  ///< own troop's LocalInfo(k-1), when required
  std::vector<GroupInfo> groups_prev;   ///< GroupInfo(k-1) of the other live leaders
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
  bool leads = false;
  bool local_prev = false;   ///< own troop's LocalInfo(k-1)
  bool groups_prev = false;  ///< GroupInfo(k-1) of every other live leader
};

/// One robot's controller (leader or follower by the scenario and by losses):
/// a pure state machine, the same object in an agent process and in-process.
class TroopBrain {
 public:
  TroopBrain(const Scenario& s, RobotId self);

  RobotId self() const { return self_; }
  TroopId troop() const { return troop_->id; }
  /// The troop's robot ids, in order (the order Observation::troop must follow).
  const std::vector<RobotId>& troop_robots() const { return troop_->robots; }

  /// What step() at tick k needs, given the troop's states at k.
  Needs needs(Tick k, const std::vector<RobotState>& troop) const;
  Decision step(const Observation& obs);

 private:
  /// Index in the troop of its current leader: the first robot not lost.
  std::size_t leader_index(const std::vector<RobotState>& troop) const;
  Decision lead(const Observation& obs, std::size_t me);
  Decision follow(const Observation& obs, std::size_t me, std::size_t leader);
  WheelCommand finish(const Twist& desired, const RobotState& me, Tick k) const;
  GroupInfo group_info(const Observation& obs, std::size_t me, const Twist& u) const;

  const Scenario& scenario_;
  const TroopSpec* troop_ = nullptr;
  RobotId self_;
  std::size_t index_ = 0;                 ///< own index in the troop
  std::optional<std::size_t> route_for_;  ///< the leader index the route was built for
  std::optional<PathFollower> route_;
  std::optional<std::size_t> prev_leader_;
};

}  // namespace shoal
