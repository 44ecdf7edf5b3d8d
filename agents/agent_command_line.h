#pragma once
// shoal-agent's command line (docs/options.md).
#include "agent_node.h"
#include "node_main.h"

namespace shoal {

/// Parses and checks it; options.robots and the default --identity are set.
CommandLine<AgentOptions> agent_command_line(int argc, char** argv);

}  // namespace shoal
