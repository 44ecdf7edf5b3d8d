#pragma once
#include <cstddef>

#include "method/claim.h"
#include "method/messages.h"
#include "scenario/scenario_bounds.h"
#include "shoal.h"

namespace shoal::wire {

// The IDL's bounds (idl/shoal.idl's constants), checked on receive because
// Fast DDS 2.9 does not.
inline constexpr std::size_t kMaxHull = msg::kMaxHull;
inline constexpr std::size_t kMaxClaimEntries = msg::kMaxClaimEntries;
inline constexpr std::size_t kMaxClaimVertices = msg::kMaxClaimVertices;
inline constexpr std::size_t kMaxSubLeaders = msg::kMaxSubLeaders;
inline constexpr std::size_t kMaxAssignments = msg::kMaxAssignments;
inline constexpr std::size_t kMaxStanding = msg::kMaxStanding;
inline constexpr std::size_t kMaxStandby = msg::kMaxStandby;
inline constexpr std::size_t kMaxOrders = msg::kMaxOrders;
inline constexpr std::size_t kMaxClusterSize = msg::kMaxClusterSize;
inline constexpr std::size_t kMaxLost = msg::kMaxLost;
inline constexpr std::size_t kMaxReadyRobots = msg::kMaxReadyRobots;
inline constexpr std::size_t kMaxScenarioText = msg::kMaxScenarioText;
inline constexpr std::size_t kMaxScenarioName = msg::kMaxScenarioName;
inline constexpr std::size_t kMaxRunId = msg::kMaxRunId;
inline constexpr std::size_t kMaxRejectCauses = msg::kMaxRejectCauses;
inline constexpr std::size_t kMaxRejectCause = msg::kMaxRejectCause;
/// Instances a reader or writer keeps (participant.cpp, the XML profiles'
/// max_instances): the simulator's WheelCommand reader holds one per robot.
inline constexpr std::size_t kMaxInstances = 4096;

// core knows nothing of DDS: it spells the limits it keeps to itself, and
// they are tied to the IDL's here, where both are seen.
static_assert(kMaxClaimEntries == shoal::kMaxClaimEntries &&
                  kMaxClaimVertices == shoal::kMaxClaimVertices,
              "the claim bounds of idl/shoal.idl and core/method/claim.h");
static_assert(kMaxHull == kMaxHullPostures && kMaxSubLeaders == shoal::kMaxSubLeaders &&
                  kMaxAssignments == shoal::kMaxAssignments && kMaxStanding == shoal::kMaxStanding,
              "the bounds of LocalInfo and GroupInfo in idl/shoal.idl and core/method/messages.h");
static_assert(kMaxOrders == shoal::kMaxOrders && kMaxClusterSize == shoal::kMaxClusterSize &&
                  kMaxClusterSize == kMaxStandby + 2,
              "GroupInfo.orders' bounds in idl/shoal.idl and core/method/messages.h");
// The scenario loader refuses what these bounds could not carry.
static_assert(kMaxAssignments == kMaxTroopRobots && kMaxHull >= kMaxTroopRobots);
static_assert(kMaxInstances == kMaxScenarioRobots);
static_assert(kMaxScenarioName == kMaxScenarioNameLength);
static_assert(kMaxScenarioText == kMaxScenarioBytes);

}  // namespace shoal::wire
