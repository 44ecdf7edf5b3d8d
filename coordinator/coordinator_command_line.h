#pragma once
// shoal-coordinator's command line (docs/options.md).
#include "coordinator_node.h"
#include "node_main.h"

namespace shoal {

/// Parses and checks it.
CommandLine<CoordinatorOptions> coordinator_command_line(int argc, char** argv);

}  // namespace shoal
