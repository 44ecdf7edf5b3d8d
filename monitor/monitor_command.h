#pragma once
// `shoal monitor`: its options and what it does (docs/monitor.md).
#include <CLI/CLI.hpp>
#include <string>

#include "participant.h"

namespace shoal {

struct MonitorOptions {
  int domain = -1;  ///< -1: $SHOAL_DOMAIN, else Shoal's default
  std::string run;  ///< empty: every run on the domain, each in its own block
  DdsOptions dds;
  std::string profile;
  bool once = false, json = false;
  double window_s = 1;    ///< rates and latency over this many seconds
  double timeout_s = 30;  ///< --once: how long to wait for a running swarm
  int prometheus_port = 0;
  std::string log_level;
};

/// Registers the `monitor` subcommand on `app`, filling `o`.
CLI::App* add_monitor_command(CLI::App& app, MonitorOptions& o);
/// Runs it: 0 when it ended as asked, 1 when --once saw nothing of Shoal (or
/// not the --run) in time, 2 for bad input, 3 when DDS could not be set up.
int run_monitor(MonitorOptions o);

}  // namespace shoal
