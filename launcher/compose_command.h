#pragma once
// `shoal compose`: a compose file running a scenario as containers of the
// Shoal image, one service per process `shoal run` would start.
#include <CLI/CLI.hpp>
#include <string>

namespace shoal {

struct ComposeOptions {
  std::string scenario;
  std::string out;  ///< folder for compose.yaml and run/ (scenario, report)
  bool agent_per_troop = false;
  unsigned robots_per_agent = 1;
  std::string discovery = "simple";  ///< simple or server
  std::string transport = "udp";     ///< udp, or shm (one IPC and network namespace)
  std::string image = "localhost/shoal:latest";
  std::string mode = "lockstep";
  int domain = -1;
  std::string run;  ///< run id; empty: one of its own
  double ready_timeout_s = 0;
  double loss_timeout_s = 3;  ///< seconds of silence before the simulator declares a robot lost
};

/// Adds the `compose` subcommand and its options to `app`.
CLI::App* add_compose_command(CLI::App& app, ComposeOptions& o);
/// Writes o.out/compose.yaml and o.out/run/scenario.yaml. Returns the exit
/// code: 0 written, 2 bad input (the message says what and where).
int compose_scenario(const ComposeOptions& o);

}  // namespace shoal
