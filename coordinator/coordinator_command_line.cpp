#include "coordinator_command_line.h"

#include "cli_checks.h"
#include "keystore.h"
#include "security_options.h"

namespace shoal {

CommandLine<CoordinatorOptions> coordinator_command_line(int argc, char** argv) {
  CLI::App app{
      "shoal-coordinator: arbitrates risk clusters of more than two troops over DDS.\n"
      "It needs nothing else: the scenario comes from the simulator."};
  CommandLine<CoordinatorOptions> cl;
  CoordinatorOptions& o = cl.options;
  add_domain_option(app, cl.domain, "42");
  app.add_option("--profile", o.dds.profile_file, "Fast DDS XML profiles file")
      ->check(CLI::ExistingFile);
  add_run_size_options(app, o.agents, o.global_writers);
  add_discovery_options(app, o.dds);
  add_monitoring_options(app, o.dds);
  add_security_options(app, o.dds, keystore::kCoordinator);
  add_run_option(app, o.run, "default: the only run on the domain");
  app.add_option("--scenario-wait", o.scenario_wait_s, "seconds to wait for the simulator")
      ->check(cli::wait_seconds());
  app.add_option("--idle-timeout", o.idle_timeout_s, "seconds without a new tick before giving up")
      ->check(cli::wait_seconds());
  add_log_level_option(app, cl.log_level);
  cl.exit = parse_command_line(app, argc, argv);
  return cl;
}

}  // namespace shoal
