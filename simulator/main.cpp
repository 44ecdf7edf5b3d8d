// shoal-sim: the World, the clock and the failure detector of a run.
#include "sim_command_line.h"

int main(int argc, char** argv) {
  return shoal::guarded_main("shoal-sim", [&] {
    auto cl = shoal::sim_command_line(argc, argv);
    if (cl.exit) return *cl.exit;
    shoal::setup_logging("shoal-sim", cl.log_level);
    return shoal::run_simulator(cl);
  });
}
