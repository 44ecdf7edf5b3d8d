#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "method/claim.h"
#include "model/robot_state.h"

namespace shoal {

/// The troop's phase (docs/method.md "Phases").
enum class TroopMode : std::uint8_t {
  maintenance = 0,
  bifurcation = 1,
  unification = 2,
  reaching = 3,
  arrived = 4,
};
inline constexpr std::uint8_t kTroopModeCount = 5;
const char* to_string(TroopMode m);

/// Whole and on its way (maintenance or reaching): not split, not reuniting, not arrived.
inline bool in_formation(TroopMode m) {
  return m == TroopMode::maintenance || m == TroopMode::reaching;
}

/// How a troop answers a conflict (docs/method.md "Phases", "Other sectors").
enum class Maneuver : std::uint8_t {
  none = 0,        ///< no conflict, or the priority troop (it never changes)
  pending = 1,     ///< non-priority, frontal or overtaken: bypass planned, not started
  split = 2,       ///< two subgroups along mirrored Lorenz paths
  one_lobe = 3,    ///< the whole troop along one Lorenz lobe
  yield = 4,       ///< crossing: stop short of the priority troop's corridor
  follow = 5,      ///< same direction behind the priority troop: keep the gap
  keep_right = 6,  ///< baseline strategy: shift right while the risk lasts
  park = 7,        ///< each robot on its own path to its goal among a parked troop (peer)
};
inline constexpr std::uint8_t kManeuverCount = 8;
const char* to_string(Maneuver m);

/// What a troop ranked below others in its cluster does (docs/method.md
/// "Plan"), each option with the claim it publishes.
enum class PlanOption : std::uint8_t {
  go_on = 0,      ///< its own way at its cruise speed
  slow_down = 1,  ///< its own way at a fraction of its cruise speed
  wait = 2,       ///< it stands where it is
  make_way = 3,   ///< it moves out of the higher troops' ways, to stand there
};
inline constexpr std::uint8_t kPlanOptionCount = 4;
const char* to_string(PlanOption o);

/// One sub-leader's bypass, as parameters every robot rebuilds the path from.
struct SubLeaderPlan {
  RobotId robot = 0;
  std::int32_t side = 1;  ///< +1 left of the corridor's centre line, -1 right
  Vec2 origin = Vec2::Zero();
  double k = 0;  ///< m per Lorenz unit
  std::uint32_t i_start = 0, i_end = 0;
  double speed = 0;  ///< m/s, the synchronised speed for the next tick
  Vec2 apogee = Vec2::Zero();
};

/// What one robot does in the current phase.
enum class Role : std::uint8_t {
  route = 0,     ///< the troop's leader on its route
  slot = 1,      ///< SBC to its slot behind the original leader
  bypass = 2,    ///< a sub-leader on its Lorenz path
  flock = 3,     ///< modified SBC behind a sub-leader or set leader
  set_lead = 4,  ///< leads a proximity set back to its slot (unification)
};
inline constexpr std::uint8_t kRoleCount = 5;

struct Assignment {
  RobotId robot = 0;
  Role role = Role::slot;
  RobotId ref = 0;            ///< the robot it flocks behind (flock)
  double l_d = 0, psi_d = 0;  ///< frozen separation and world-frame bearing (flock)
  std::uint32_t set = 0;      ///< proximity set index (unification)
  /// Unification: the straight way to the slot passes a parked troop, so the
  /// robot drives at this point first (the next corner of its planned way).
  std::optional<Vec2> via;
  /// Unification: the way to the slot crosses the corridor of the troop now
  /// answered: the robot waits where it is.
  bool hold = false;
};

/// L_i: what a leader tells its own troop each tick: its pose and
/// speeds, the troop's phase, and, while it avoids, the plan every robot
/// executes at the next tick.
struct LocalInfo {
  TroopId troop = 0;
  Tick tick = 0;
  RobotId leader = 0;
  Pose2 leader_pose;
  Twist leader_twist;
  TroopMode mode = TroopMode::maintenance;
  bool priority = false;
  bool risk = false;
  Maneuver maneuver = Maneuver::none;
  TroopId peer = 0;               ///< the troop it is in conflict with (risk)
  std::uint64_t epoch = 0;        ///< decision epoch: the tick it was taken + 1; 0 none
  double f_self = 0, f_peer = 0;  ///< priority f of the decision (docs/method.md "Priority")
  double alpha = 0;               ///< meeting angle (rad)
  double sigma = 0;               ///< Lorenz sigma(alpha)
  Vec2 forward = Vec2::UnitX();   ///< f of the bypass
  Tick split_tick = 0;
  double speed_cap = -1;                  ///< m/s ceiling on the leader's speed; < 0: none
  double route_shift = 0;                 ///< m, lateral shift of the route (keep-right), + left
  std::vector<SubLeaderPlan> subleaders;  ///< at most 2
  std::vector<Assignment> assignments;    ///< one per robot while not in maintenance
  /// More than two troops: where robots of other troops stand still near the
  /// troop (arrived or waiting; from their leaders' GroupInfo, which the
  /// followers do not get), nearest the leader first: a follower off its slot
  /// goes round them on its way back to it.
  std::vector<Vec2> standing;
  /// The troop's commitment holds it: its intent was not committed, or no
  /// speed above 0 cleared the other troops. Every robot stands still at the
  /// next tick (method/commitment.h).
  bool stand_still = false;
  /// The fastest every robot's centre drives at the next tick (m/s), as the
  /// troop's commitment allows; < 0: the drive's own limit.
  double commit_speed = -1;
};

struct Posture {
  RobotId robot = 0;
  Pose2 pose;
};

/// One cluster's strict order, latched (docs/method.md "Order"), as the
/// leaders' fallback holds it and echoes it in GroupInfo.
struct RankedCluster {
  std::uint32_t cluster = 0;   ///< the smallest troop id when it formed
  Tick formed = 0;             ///< the samples' tick it formed at
  Tick last_conflict = 0;      ///< the last samples' tick with a nominal conflict among its members
  std::vector<TroopId> order;  ///< rank 1 first
  bool operator==(const RankedCluster&) const = default;
};

/// Lg_i: what a leader tells the other leaders each tick: the
/// troop's progress and only its convex-hull postures.
struct GroupInfo {
  TroopId troop = 0;
  Tick tick = 0;
  RobotId leader = 0;
  Vec2 target = Vec2::Zero();
  double initial_distance = 0;    ///< d_mi (m)
  double remaining_distance = 0;  ///< d_i (m)
  double energy = 0;              ///< E_i (J), the troop's sum
  double cruise_speed = 0;        ///< m/s
  std::uint32_t size = 0;         ///< live robots
  Pose2 leader_pose;
  Twist leader_twist;
  std::vector<Posture> hull;  ///< V_Convex(P_i)
  Vec2 centroid = Vec2::Zero();
  double hull_radius = 0;
  /// The decision this leader obeys, echoed so a peer or a fallback can inherit it.
  std::uint64_t decision_epoch = 0;  ///< tick it was taken + 1; 0: none
  TroopId decision_peer = 0;
  TroopId decision_priority = 0;
  TroopMode mode = TroopMode::maintenance;
  /// Where the troop will be over the horizon (docs/method.md "Claims").
  Claim claim;
  /// What the troop has promised to keep to, and the space it asks for to
  /// move on (method/commitment.h).
  Claim commit;
  Claim intent;
  double intent_speed = 0;  ///< m/s: what the intent asks to drive at, two ticks on
  /// More than two troops: its rank in its cluster (0: in none), the option
  /// it plans by and the higher troop that holds it (0: none).
  std::uint32_t plan_rank = 0;
  PlanOption plan_option = PlanOption::go_on;
  TroopId plan_against = 0;
  double plan_speed_cap = -1;     ///< slow down: the speed it plans by (m/s); < 0: none
  Vec2 plan_spot = Vec2::Zero();  ///< make way: where the leader goes to stand
  /// More than two troops: every cluster's order as this leader's fallback
  /// holds it after this tick, so that a successor takes the troop's rank,
  /// option and orders over from the last GroupInfo its predecessor sent
  /// (docs/method.md "Succession").
  std::vector<RankedCluster> orders;
};

/// Limit of GroupInfo::hull on the wire (the IDL bound).
inline constexpr std::size_t kMaxHullPostures = 64;
inline constexpr std::size_t kMaxSubLeaders = 2;
inline constexpr std::size_t kMaxAssignments = 64;
inline constexpr std::size_t kMaxStanding = 48;
/// Limits of GroupInfo::orders on the wire: clusters, and troops in all of
/// them (a troop is in one cluster at most).
inline constexpr std::size_t kMaxOrders = 32;
inline constexpr std::size_t kMaxClusterSize = 66;

}  // namespace shoal
