#pragma once
#include <cstdint>

#include "control/avoidance.h"
#include "control/drive.h"
#include "scenario/scenario.h"

namespace shoal {

using Tick = std::uint64_t;

/// What the tracking source (the simulator) says about one robot at tick k.
struct RobotState {
  RobotId id = 0;
  TroopId troop = 0;
  Tick tick = 0;
  Pose2 pose;
  Twist applied;      ///< (v, w) applied over step k-1 -> k
  double energy = 0;  ///< J consumed so far
  RayReadings rays{};
  bool arrived = false;
  bool lost = false;
};

/// Wheel speeds a robot wants applied over step k -> k+1.
struct WheelCommand {
  RobotId id = 0;
  Tick tick = 0;
  WheelSpeeds wheels;
  bool avoiding = false;  ///< the local collision avoidance layer acted
};

}  // namespace shoal
