#pragma once
// The command lines of a run's processes, started by hand: the arguments
// `shoal run` gives shoal-sim, shoal-coordinator and each shoal-agent
// (launcher/run_command.cpp), one robot per agent process. Built here, not
// taken from the launcher, so that a change there shows up as a difference
// between this run and `shoal run`, not as a silent change of this test.
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace shoal::test {

struct HandRun {
  std::string scenario_file;  ///< the run folder's copy, as `shoal run` makes it
  std::string out_dir;        ///< the run folder
  std::string run_id;
  int domain = 0;
  std::string profile;            ///< --profile for every process
  std::string discovery_server;   ///< IPv4:PORT of a Discovery Server; empty: simple discovery
  double loss_timeout_s = 20;     ///< as the system tests': two cores shared by 14 processes
  std::string mode = "lockstep";  ///< or "realtime", at `rate` ticks per wall-clock second
  double rate = 20;
};

/// `shoal run`'s ready timeout for `agents` agent processes.
double ready_timeout_for(std::size_t agents);

std::vector<std::string> sim_command(const HandRun& r, const Scenario& s);
/// Empty when the scenario runs no coordinator.
std::vector<std::string> coordinator_command(const HandRun& r, const Scenario& s);
std::vector<std::string> agent_command(const HandRun& r, const Scenario& s, RobotId robot);
/// fast-discovery-server listening on r.discovery_server.
std::vector<std::string> discovery_server_command(const HandRun& r);

}  // namespace shoal::test
