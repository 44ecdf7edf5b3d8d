#pragma once
// A hand-started run on a LAN of namespaces: the simulator and the
// coordinator on host "sim", each troop's agents on host "troop<id>", the way
// docs/hosts.md lays a swarm out. Shared by the hosts tests and the lossy run
// (lossy_run.h), so that both start the run the same way.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "child_process.h"
#include "hand_run.h"
#include "host_lan.h"
#include "scenario/scenario.h"

namespace shoal::test {

/// The host troop `t`'s agents run on.
std::string troop_host(TroopId t);
/// "sim", then each troop's host: what a HostLan for `s` must hold.
std::vector<std::string> run_hosts(const Scenario& s);

struct LanRunEnd {
  std::map<std::string, int> exit_codes;  ///< per process label
  std::string error;                      ///< empty, or what did not end in time
};

/// Starts the simulator, the coordinator (when `s` runs one) and one agent
/// per robot, each in its host's namespace, logging to r.out_dir; waits up to
/// `bound_s` for the simulator to end, then for the others. The processes are
/// appended to `processes`, which the caller owns, so that it can kill what is
/// left when a test ends early.
LanRunEnd run_on_lan(HostLan& lan, const HandRun& r, const Scenario& s, double bound_s,
                     std::vector<std::unique_ptr<ChildProcess>>& processes);

}  // namespace shoal::test
