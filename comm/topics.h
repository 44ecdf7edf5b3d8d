#pragma once
#include <string>

#include "scenario/scenario.h"

/// Every topic and partition name of Shoal, in one place (ARCHITECTURE.md "DDS layout").
namespace shoal::topics {

inline constexpr const char* kRobotState = "shoal/robot_state";
inline constexpr const char* kWheelCommand = "shoal/wheel_command";
inline constexpr const char* kLocalInfo = "shoal/local_info";
inline constexpr const char* kGroupInfo = "shoal/group_info";
inline constexpr const char* kArbitration = "shoal/arbitration";
inline constexpr const char* kCoordinatorTick = "shoal/coordinator_tick";
inline constexpr const char* kRunStatus = "shoal/run_status";
inline constexpr const char* kScenario = "shoal/scenario";
inline constexpr const char* kReady = "shoal/ready";

inline constexpr const char* kGlobalPartition = "shoal/global";
inline constexpr const char* kActuationPartition = "shoal/actuation";
inline constexpr const char* kRunPartition = "shoal/run";
inline constexpr const char* kAnyTroopPartition = "shoal/troop/*";
inline std::string troop_partition(TroopId t) {
  return "shoal/troop/" + std::to_string(t);
}

}  // namespace shoal::topics
