#include "coordinator_command_line.h"

#include "keystore.h"

namespace shoal {

CommandLine<CoordinatorOptions> coordinator_command_line(int argc, char** argv) {
  CLI::App app{
      "shoal-coordinator: arbitrates risk clusters of more than two troops over DDS.\n"
      "It needs nothing else: the scenario comes from the simulator."};
  CommandLine<CoordinatorOptions> cl;
  add_domain_option(app, cl.domain, "42");
  app.add_option("--profile", cl.options.dds.profile_file, "Fast DDS XML profiles file")
      ->check(CLI::ExistingFile);
  add_run_size_options(app, cl.options.agents, cl.options.global_writers);
  add_join_options(app, cl.options, keystore::kCoordinator, "a new tick");
  add_log_level_option(app, cl.log_level);
  cl.exit = parse_command_line(app, argc, argv);
  return cl;
}

}  // namespace shoal
