#pragma once
// shoal-sim's command line (docs/options.md), and what it asks of the
// scenario it names.
#include <string>
#include <vector>

#include "node_main.h"
#include "sim_node.h"

namespace shoal {

struct SimCommandLine : CommandLine<SimOptions> {
  std::vector<std::string> losses;  ///< --lose, checked once the scenario is read
};

/// Parses and checks it; --tracking-delay is parsed, --lose waits for the scenario.
SimCommandLine sim_command_line(int argc, char** argv);

/// Reads and checks the scenario the command line names, fills in what
/// depends on it (the run id, --lose, the domain), and runs the simulator.
/// 2 for a scenario or a flag that does not fit it, else SimNode::run's code.
int run_simulator(SimCommandLine& cl);

}  // namespace shoal
