#pragma once
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "control/frenet.h"
#include "method/arbitration.h"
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
  std::vector<GroupInfo> groups_prev;   ///< GroupInfo(k-1) of the other live leaders, by troop id
  /// A live coordinator's Arbitrations answering the samples of k-1 (all it
  /// published for that stamp): a leader obeys the one that binds its troop
  /// rather than its own fallback's.
  std::optional<std::vector<Arbitration>> arbitrations_prev;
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

/// One robot's controller: a pure state machine, the same object in an agent
/// process and in-process. Every robot acts at tick k on its troop's plan of
/// k - 1 (the leader's LocalInfo; the leader its own), so a decision reaches
/// the whole troop at the same tick. The troop's leader (the first robot not
/// lost) also runs the troop's side of the method: risk, priority, the
/// bypass, unification (ALGORITHM.md sections 4 to 7), and publishes the plan.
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

  /// As a leader with more than two troops in the run: the arbitrations its
  /// own Arbiter holds in force after the last step (null otherwise).
  const std::vector<Arbitration>* arbitrations() const {
    return arbiter_ ? &arbiter_->current() : nullptr;
  }

 private:
  std::size_t leader_index(const std::vector<RobotState>& troop) const;
  std::size_t index_of(RobotId id) const;
  Twist execute(const Observation& obs, std::size_t leader);
  Twist drive_route(const RobotState& st, double speed_cap, double shift);
  Twist drive_park(const RobotState& st, TroopId parked);
  /// Straight at the robot's own goal on forward arcs, at most v; stops well
  /// inside the arrival radius, or inside it with the goal off its nose.
  Twist drive_home(const RobotState& st, double v) const;
  /// Straight at `point` on forward arcs, at most v.
  Twist drive_at(const RobotState& st, const Vec2& point, double v) const;
  /// The leader's path to its goal round an arrived troop (false: none found).
  bool plan_detour(const GroupInfo& own, const GroupInfo& parked);
  /// A detour round an arrived troop on the straight way on, decision or not.
  void go_round_parked(const Observation& obs, TroopMode mode);
  /// Back to a straight route once the way on is clear of that troop.
  void end_detour(const Observation& obs, TroopMode mode);
  Twist drive_bypass(const RobotState& st, const SubLeaderPlan& sp, Tick split_tick);
  WheelCommand finish(const Twist& desired, const RobotState& me, Tick k) const;
  LocalInfo coordinate(const Observation& obs, const Twist& applied);
  void decide(LocalInfo& p, const Observation& obs);
  bool arbitrated(LocalInfo& p, const Observation& obs);
  const GroupInfo* unfinished_bypass(const LocalInfo& p, const Observation& obs) const;
  double yield_cap(const Observation& obs, const GroupInfo& q, bool halt_outside) const;
  static void clear_risk(LocalInfo& p);
  void maneuver(LocalInfo& p, const Observation& obs, const GroupInfo& peer);
  void unify(LocalInfo& p, const Observation& obs);
  void route_reunion_round_parked(LocalInfo& p, const Observation& obs,
                                  const std::vector<int>& sets);
  void hold_reunion_short_of(LocalInfo& p, const Observation& obs) const;
  std::size_t steers_alone(const Assignment& a, const std::vector<RobotState>& troop,
                           std::size_t l0) const;
  Vec2 slot_of(const std::vector<RobotState>& troop, std::size_t l0, std::size_t i) const;
  bool still_passed(const GroupInfo& own, const GroupInfo& peer) const;
  GroupInfo group_info(const Observation& obs, const Twist& u, const LocalInfo& p) const;
  /// The leader's way to its goal from where it stands: its detour's rest, or straight.
  std::vector<Vec2> way_ahead(const RobotState& me) const;

  const Scenario& scenario_;
  const TroopSpec* troop_ = nullptr;
  RobotId self_;
  std::size_t index_ = 0;               ///< own index in the troop
  LocalInfo plan_;                      ///< the plan this robot acts on at its next tick
  std::optional<GroupInfo> own_group_;  ///< as leader: its GroupInfo(k-1)
  std::uint64_t cleared_epoch_ = 0;     ///< the last decision whose risk cleared
  std::map<TroopId, TroopId>
      cleared_priority_;  ///< peer -> priority troop of the last cleared decision
  bool follows_ = false;  ///< the latched decision: N follows P (clears by geometry only)
  // More than two troops: this leader's Arbiter, and the arbitration it obeys.
  std::optional<Arbiter> arbiter_;
  std::uint64_t obeyed_epoch_ = 0;
  TroopId obeyed_priority_ = 0;
  TroopId obeyed_active_ = 0;
  std::uint64_t made_active_epoch_ = 0;  ///< on standby, but made active (cannot wait)
  double yield_room_ = 0;                ///< m kept beyond a corridor's clearance, in a cluster
  TroopId bypass_around_ = 0;            ///< the troop the current bypass goes around
  std::map<TroopId, double> formation_radius_;  ///< more than two troops: each formation's radius
  std::optional<std::size_t> prev_leader_;
  // Route following (as the troop's leader).
  std::optional<PathFollower> route_;
  std::optional<std::size_t> route_for_;
  Vec2 route_from_ = Vec2::Zero();
  double route_shift_ = 0;
  // More than two troops: the leader's way round an arrived troop on its route.
  std::optional<Polyline> detour_;
  TroopId detour_around_ = 0;
  bool route_is_detour_ = false;
  bool on_route_ = false;
  // Reuniting round a parked troop: each robot's last plan, by robot.
  struct ReunionMemo {
    bool valid = false;
    Vec2 from = Vec2::Zero(), to = Vec2::Zero();
    std::size_t parked = 0;
    double hard = 0;
    std::optional<Vec2> via;
  };
  std::map<RobotId, ReunionMemo> reunion_memo_;
  // Parking among a parked troop: its own path, planned once.
  std::optional<PathFollower> park_;
  std::optional<TroopId> park_for_;
  // Bypass following (as a sub-leader).
  std::optional<PathFollower> bypass_;
  std::optional<Tick> bypass_for_;
};

}  // namespace shoal
