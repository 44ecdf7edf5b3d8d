// shoal-agent: one robot (or, with --robots, several) as a DDS participant.
#include "agent_command_line.h"

int main(int argc, char** argv) {
  return shoal::node_main<shoal::AgentNode>("shoal-agent", shoal::agent_command_line, argc, argv);
}
