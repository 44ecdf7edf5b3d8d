#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "world/robot_state.h"

namespace shoal {

/// The troop's phase (ALGORITHM.md sections 6 and 7).
enum class TroopMode : std::uint8_t {
  maintenance = 0,
  bifurcation = 1,
  unification = 2,
  reaching = 3,
  arrived = 4,
};
inline constexpr std::uint8_t kTroopModeCount = 5;
const char* to_string(TroopMode m);

/// L_i: what a leader tells its own troop each tick (section 3).
struct LocalInfo {
  TroopId troop = 0;
  Tick tick = 0;
  RobotId leader = 0;
  Pose2 leader_pose;
  Twist leader_twist;
  TroopMode mode = TroopMode::maintenance;
  bool priority = false;
  bool risk = false;
};

struct Posture {
  RobotId robot = 0;
  Pose2 pose;
};

/// Lg_i: what a leader tells the other leaders each tick (section 3): the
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
  std::uint64_t decision_epoch = 0;
};

/// Limit of GroupInfo::hull on the wire (the IDL bound).
inline constexpr std::size_t kMaxHullPostures = 64;

}  // namespace shoal
