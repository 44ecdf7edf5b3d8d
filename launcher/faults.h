#pragma once
// Faults `shoal run` injects into its own processes, on the run's clock:
// --kill ROBOT@SECONDS (kill -9 that robot's agent) and --stall
// ROBOT@SECONDS:DURATION (freeze it with SIGSTOP for DURATION wall-clock
// seconds, then SIGCONT: a process descheduled or swapped out, not dead).
// --kill sim@SECONDS kills the simulator itself: the agents and the
// coordinator must then end on their own (silence_limit_s).
#include <string>

#include "scenario/scenario.h"

namespace shoal {

struct Fault {
  RobotId robot = 0;       ///< 0: the coordinator
  double at_s = 0;         ///< run's clock (tick x dt) at which it strikes
  double for_s = 0;        ///< 0: a kill; > 0: a stall of that many wall-clock seconds
  bool simulator = false;  ///< --kill sim@SECONDS (robot is then 0)
};

/// How long the agents and the coordinator of a run go without a new tick
/// before they call the simulator gone and exit 1 (their --idle-timeout): a
/// lockstep tick legitimately waits up to the loss timeout for a silent
/// robot, and a loaded machine adds to that; 8 s with the default 3 s.
double silence_limit_s(double loss_timeout_s);

/// Parses a --kill (`stall` false) or --stall value, checking it against the
/// scenario: a robot of it, a coordinator that runs, a time before the limit.
/// Throws std::invalid_argument with a message naming the value and what was expected.
Fault parse_fault(const std::string& text, bool stall, const Scenario& s, bool coordinator_runs,
                  const std::string& why_no_coordinator);

}  // namespace shoal
