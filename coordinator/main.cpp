// shoal-coordinator: arbitrates risk clusters of three or more troops.
#include "coordinator_command_line.h"

int main(int argc, char** argv) {
  return shoal::node_main<shoal::CoordinatorNode>("shoal-coordinator",
                                                  shoal::coordinator_command_line, argc, argv);
}
