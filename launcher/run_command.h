#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace shoal {

struct RunOptions {
  std::string scenario;  ///< path or built-in name; empty: the default
  std::string mode = "lockstep";
  double rate_hz = 20;
  std::string out;                           ///< run folder; empty: runs/<scenario>-<timestamp>
  int domain = -1;                           ///< -1: $SHOAL_DOMAIN, else the scenario's
  unsigned robots_per_agent = 1;             ///< robots hosted per agent process (within a troop)
  bool agent_per_troop = false;              ///< one agent process per troop
  std::vector<std::string> kills;            ///< ROBOT@SECONDS: SIGKILL that robot's agent
  std::vector<std::string> stalls;           ///< ROBOT@SECONDS:DURATION: SIGSTOP it that long
  std::vector<std::string> losses;           ///< ROBOT@TICK: declare that robot lost at TICK
  std::vector<std::string> tracking_delays;  ///< ROBOT=TICKS, passed to the simulator
  double loss_timeout_s = 3;
  std::string profile;
  std::string log_level;
  bool quiet = false;
  bool in_process = false;            ///< step World and brains in this process, no DDS
  std::string strategy;               ///< overrides the scenario's strategy when set
  std::optional<std::uint64_t> seed;  ///< overrides the scenario's seed (re-draws random_troops)
  bool no_coordinator = false;        ///< never start shoal-coordinator (the leaders' fallback)
  bool statistics = false;            ///< every process publishes Fast DDS statistics
  /// simple, server (a Fast DDS Discovery Server started for the run), or
  /// auto: server from kServerFromProcesses agent processes on.
  std::string discovery = "auto";
  std::string run;  ///< the run id, its partitions shoal/<run>/...; empty: one of its own
  /// Seconds the simulator waits for every process to be Ready and matched,
  /// and the agents for the Scenario; 0: 60, plus a second per agent process
  /// beyond 20 (discovery grows with the square of the processes: 98 robot
  /// processes took 51 s on a quiet 2-core machine, 114 s beside two CPU hogs).
  double ready_timeout_s = 0;
};

/// `shoal run`: validates, starts the simulator and the agents, shows progress,
/// collects logs into the run folder and prints the summary. Returns the exit
/// code: 0 success, 1 a robot collided / did not arrive / a process crashed,
/// 2 bad input, 3 the run could not start.
int run_scenario(const RunOptions& o);

}  // namespace shoal
