#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "faults.h"
#include "run_protocol.h"
#include "scenario/scenario.h"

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
  bool no_catch_up = false;           ///< `catch_up: false`: no troop exceeds its cruise speed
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
  /// --secure: DDS-Security with this keystore (run_secure.h); empty with
  /// `secure` set: a keystore made in the run folder.
  std::string secure;
  bool secure_on = false;
};

/// One process of a run: what `shoal run` starts, or `shoal compose` puts in a service.
struct PlannedProcess {
  std::string label;  ///< "shoal-sim", "shoal-agent 101,102" ...
  std::string log;    ///< its log file's name in the run folder
  std::vector<std::string> argv;
  std::vector<RobotId> robots;  ///< an agent's robots; empty for the others
};

/// Where a run's processes find their programs and files, and each other: the
/// launcher's own paths for `shoal run`, the image's for `shoal compose`.
struct PlanPlaces {
  std::string bin;                ///< folder of shoal-sim, shoal-agent, shoal-coordinator
  std::string scenario;           ///< the scenario file every process reads
  std::string dir;                ///< the run folder, where shoal-sim writes the report
  std::string discovery_address;  ///< IPv4:PORT of the Discovery Server, when one runs
};

/// Every process of a run and its argv, as `shoal run` starts them.
struct RunPlan {
  std::optional<PlannedProcess> discovery_server;
  PlannedProcess sim;
  std::optional<PlannedProcess> coordinator;
  std::vector<PlannedProcess> agents;
};

/// The processes `o` asks for on scenario `s` (already checked): the agents
/// grouped per robot, per --robots-per-agent or per troop, the coordinator
/// when one runs, a Discovery Server for --discovery server (or auto, from
/// kServerFromProcesses agents on). `faults` and `losses` reach the simulator.
RunPlan plan_run(const Scenario& s, const RunOptions& o, std::uint32_t domain,
                 const std::string& run_id, const PlanPlaces& at,
                 const std::vector<Fault>& faults = {}, const std::vector<run::Loss>& losses = {});

/// `shoal run`: validates, starts the simulator and the agents, shows progress,
/// collects logs into the run folder and prints the summary. Returns the exit
/// code: 0 success, 1 a robot collided / did not arrive / a process crashed,
/// 2 bad input, 3 the run could not start.
int run_scenario(const RunOptions& o);

}  // namespace shoal
