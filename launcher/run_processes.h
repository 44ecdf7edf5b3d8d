#pragma once
// The processes of one `shoal run` over DDS, from start to exit: spawned from
// the plan, supervised while the simulator runs (its output shown, the faults
// fired on its clock), then reaped and judged.
#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "child_process.h"
#include "faults.h"
#include "run_command.h"
#include "run_protocol.h"

namespace shoal {

struct RunProcesses {
  std::ofstream sim_log;  ///< the simulator's output, as it prints it
  std::unique_ptr<ChildProcess> discovery_server;
  std::unique_ptr<ChildProcess> sim;
  std::unique_ptr<ChildProcess> coordinator;
  std::vector<std::unique_ptr<ChildProcess>> agents;
  std::map<RobotId, ChildProcess*> host_of;  ///< the agent hosting each robot
};

/// Starts the plan's processes in `dir`, the Discovery Server first (clients
/// retry until it answers, but each retry is a wait), the simulator's output piped.
RunProcesses spawn_run(const RunPlan& plan, const std::string& dir,
                       const std::string& discovery_address, bool quiet);

/// Waits for the simulator to exit, showing its output and firing `faults`
/// once the run's clock reaches them; SIGINT and SIGTERM stop the simulator.
/// Returns the last mark the simulator printed (s), -1 without one.
double supervise_run(RunProcesses& p, const std::vector<Fault>& faults, bool quiet);

/// What the run asked for, to tell an expected exit from a crash.
struct RunEnd {
  std::string dir;
  std::uint32_t domain = 0;
  double loss_timeout_s = 3;
  std::vector<Fault> faults;
  std::vector<run::Loss> losses;
  double run_clock = -1;  ///< supervise_run's
};

/// Ends every process once the simulator has exited, reports those that
/// crashed, cleans the shared memory up and writes exits.json. Returns the
/// exit code when there is no report to read (the simulator died or failed);
/// otherwise nullopt, with `crashed` set when some other process crashed.
std::optional<int> reap_run(RunProcesses& p, const RunEnd& end, bool* crashed);

/// Installs the SIGINT and SIGTERM handlers supervise_run answers.
void catch_interrupts();

}  // namespace shoal
