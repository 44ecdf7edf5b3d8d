#pragma once
#include <cstddef>

#include "scenario/scenario_bounds.h"

namespace shoal::wire {

// The IDL's bounds, checked on receive because Fast DDS 2.9 does not.
inline constexpr std::size_t kMaxHull = 64;
inline constexpr std::size_t kMaxClaimEntries = 24;
inline constexpr std::size_t kMaxClaimVertices = 8;
inline constexpr std::size_t kMaxSubLeaders = 2;
inline constexpr std::size_t kMaxAssignments = 64;
inline constexpr std::size_t kMaxStanding = 48;
inline constexpr std::size_t kMaxStandby = 64;
inline constexpr std::size_t kMaxOrders = 32;
inline constexpr std::size_t kMaxClusterSize = 66;
inline constexpr std::size_t kMaxLost = 1024;
inline constexpr std::size_t kMaxReadyRobots = 1024;
inline constexpr std::size_t kMaxScenarioText = 60000;
inline constexpr std::size_t kMaxScenarioName = 256;
inline constexpr std::size_t kMaxRunId = 64;
inline constexpr std::size_t kMaxRejectCauses = 64;
inline constexpr std::size_t kMaxRejectCause = 128;
/// Instances a reader or writer keeps (participant.cpp, the XML profiles'
/// max_instances): the simulator's WheelCommand reader holds one per robot.
inline constexpr std::size_t kMaxInstances = 4096;

// The scenario loader refuses what these bounds could not carry (core knows
// nothing of DDS: its bounds are checked against the wire's here).
static_assert(kMaxAssignments == kMaxTroopRobots && kMaxHull >= kMaxTroopRobots);
static_assert(kMaxInstances == kMaxScenarioRobots);
static_assert(kMaxScenarioName == kMaxScenarioNameLength);
static_assert(kMaxScenarioText == kMaxScenarioBytes);

}  // namespace shoal::wire
