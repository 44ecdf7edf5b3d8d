#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "control/avoidance.h"
#include "control/drive.h"
#include "control/energy.h"
#include "control/frenet.h"
#include "control/sbc.h"
#include "formation/formation.h"

namespace shoal {

using RobotId = std::uint32_t;
using TroopId = std::uint32_t;

/// One troop as the scenario declares it. robots[0] is the leader; robots[i]
/// (i >= 1) holds formation.slots[i - 1].
struct TroopSpec {
  TroopId id = 0;
  std::vector<RobotId> robots;
  Pose2 start;                 ///< the leader's start pose (heading defaults to the route's)
  Vec2 target = Vec2::Zero();  ///< the leader's goal; followers' goals are their slots there
  double cruise_speed = 0.08;  ///< m/s
  Formation formation;
};

/// Method parameters (docs/method.md) that a scenario may override.
struct MethodParams {
  double arrive_radius = 0.03;  ///< m
  double arrive_speed = 0.001;  ///< m/s
  double final_gain = 0.5;      ///< v = min(v_c, final_gain * distance) on approach
  double r_proximity = 0.12;    ///< m (unification, formation connectivity)
};

/// How troops answer a congestion risk (docs/method.md "The laws").
enum class Strategy : std::uint8_t {
  lorenz,      ///< the paper's method: priority troop, Lorenz bypass, reunification
  none,        ///< formation and local avoidance only
  keep_right,  ///< both troops shift to their right while the risk lasts
};
const char* to_string(Strategy s);
/// "lorenz", "none" or "keep-right"; nullopt for anything else.
std::optional<Strategy> parse_strategy(const std::string& name);

/// Whether a run starts the coordinator process, which arbitrates risk
/// clusters of more than two troops (docs/method.md "Clusters and their order").
enum class CoordinatorMode : std::uint8_t {
  automatic,  ///< "auto": only when the scenario has more than two troops
  on,         ///< always, even for two troops (to exercise it)
  off,        ///< never: the leaders apply the decentralised rule on their own
};
const char* to_string(CoordinatorMode m);
/// "auto", "on" or "off"; nullopt for anything else.
std::optional<CoordinatorMode> parse_coordinator_mode(const std::string& name);

/// Shoal's DDS domain when nothing says otherwise: not 0, the default of ROS 2
/// and of most DDS tools, whose traffic a swarm should neither hear nor join.
inline constexpr std::uint32_t kDefaultDomain = 42;

/// A whole run's description, validated (see scenario_loader.h).
struct Scenario {
  std::string name;
  double dt = 0.05;           ///< s per tick
  double time_limit = 120.0;  ///< simulated s before the run gives up
  /// Realtime: a robot whose newest command is older than this (s) is stopped
  /// by the simulator; within (0, the loss timeout), checked where both are known.
  double command_watchdog = 0.25;
  /// A troop late from giving way may exceed its cruise speed, back on its
  /// route, to make the time up (method/catch_up.h). `catch_up: false`, or
  /// `shoal run --no-catch-up`, keeps every troop at its cruise speed.
  bool catch_up = true;
  std::uint32_t domain =
      kDefaultDomain;  ///< DDS domain id (overridable by --domain / SHOAL_DOMAIN)
  std::uint64_t seed = 1;
  Strategy strategy = Strategy::lorenz;
  CoordinatorMode coordinator = CoordinatorMode::automatic;
  DriveLimits drive;
  SbcGains sbc;
  FrenetGains frenet;
  AvoidanceParams avoidance;
  EnergyParams energy;
  MethodParams method;
  std::vector<TroopSpec> troops;
  /// With random_troops: the draws the generator rejected before it had
  /// placed every troop (random_troops.h); nullopt when the troops are written out.
  std::optional<std::size_t> random_rejected;

  std::size_t robot_count() const;
  /// The troop a robot belongs to, and its index in that troop's robot list.
  const TroopSpec* troop_of(RobotId id, std::size_t* index = nullptr) const;
  const TroopSpec* troop(TroopId id) const;
  std::vector<RobotId> all_robots() const;  ///< troop order, then robot order
};

/// Whether troops of s can form risk clusters: more than two troops. Two
/// settle priority between their leaders; a third one is where clusters,
/// standby, arbitration and the plans of docs/method.md begin.
bool has_clusters(const Scenario& s);

/// Whether a run of s starts a coordinator (`on`, or `auto` with more than two troops).
bool wants_coordinator(const Scenario& s);

/// Where a robot starts: the leader at start, followers at their slot behind it.
Pose2 start_pose(const Scenario& s, const TroopSpec& t, std::size_t index);
/// Where a robot must end (its slot at the target, heading along the route).
Pose2 goal_pose(const Scenario& s, const TroopSpec& t, std::size_t index);
/// Every robot's goal_pose, by index, from one formation_axles.
std::vector<Pose2> goal_poses(const Scenario& s, const TroopSpec& t);
/// Heading of the troop's straight route, start to target.
double route_heading(const TroopSpec& t);
/// The unit direction of that route.
Vec2 route_direction(const TroopSpec& t);

}  // namespace shoal
