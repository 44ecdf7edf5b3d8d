#pragma once
// exits.json in the run folder: how each process of a `shoal run` ended. The
// report is the simulator's; when the simulator itself dies there is none,
// and this is what says how the others took it.
#include <string>
#include <vector>

namespace shoal {

struct ProcessExit {
  std::string role;   ///< simulator, coordinator, agent, discovery-server
  std::string label;  ///< "shoal-agent 101" ...
  int pid = 0;
  int exit_code = 0;  ///< 128 + signal when killed by one
  bool by_signal = false;
  bool stopped_by_launcher = false;  ///< it did not end on its own: SIGTERM/SIGKILL after the run
};

/// Writes DIR/exits.json: {"processes": [{role, label, pid, exit_code, signal,
/// stopped_by_launcher}]}; signal is null for a process that exited.
void write_exit_record(const std::string& dir, const std::vector<ProcessExit>& exits);

}  // namespace shoal
