#pragma once
#include <string>

#include "scenario/scenario.h"

/// Every topic and partition name of Shoal, in one place (docs/architecture.md "Topics and QoS").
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
inline constexpr const char* kAgentReport = "shoal/agent_report";

/// The partitions of one run, every name under shoal/<run>/, so that two runs
/// on one domain never hear each other. The run id is the launcher's (or a
/// hand-started simulator's own); run_id.h says which ids can be one.
class RunPartitions {
 public:
  explicit RunPartitions(const std::string& run) : prefix_("shoal/" + run + "/") {}
  /// Troop leaders' GroupInfo, Arbitration and the coordinator's ticks.
  std::string global() const { return prefix_ + "global"; }
  /// WheelCommand, agents to the simulator.
  std::string actuation() const { return prefix_ + "actuation"; }
  /// Scenario, Ready, RunStatus and AgentReport: the run's own bookkeeping.
  std::string control() const { return prefix_ + "run"; }
  /// One troop's RobotState and LocalInfo.
  std::string troop(TroopId t) const { return prefix_ + "troop/" + std::to_string(t); }
  /// Every troop partition of the run (a reader's pattern).
  std::string any_troop() const { return prefix_ + "troop/*"; }

 private:
  std::string prefix_;
};

/// Every run's control partition (a reader's pattern): where a process that is
/// not told its run looks for Scenarios.
inline constexpr const char* kEveryRunControl = "shoal/*/run";

/// Where a process joining `run` reads its Scenario: that run's control
/// partition, or every run's when it is told none (it then joins the only one).
inline std::string scenario_partition(const std::string& run) {
  return run.empty() ? kEveryRunControl : RunPartitions(run).control();
}

}  // namespace shoal::topics
