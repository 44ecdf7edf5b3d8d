// shoal-coordinator: arbitrates risk clusters of three or more troops.
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "cli_checks.h"
#include "coordinator_node.h"
#include "keystore.h"
#include "process_setup.h"
#include "scenario/scenario_bounds.h"
#include "scenario/scenario_loader.h"
#include "scenario_wait.h"
#include "security_options.h"

int main(int argc, char** argv) {
  CLI::App app{
      "shoal-coordinator: arbitrates risk clusters of more than two troops over DDS.\n"
      "It needs nothing else: the scenario comes from the simulator."};
  shoal::CoordinatorOptions o;
  int domain = -1;
  std::string log_level;
  app.add_option("--domain", domain, "DDS domain id (default $SHOAL_DOMAIN, else 42)")
      ->check(shoal::cli::domain_id());
  app.add_option("--profile", o.dds.profile_file, "Fast DDS XML profiles file")
      ->check(CLI::ExistingFile);
  app.add_option("--run-agents", o.agents,
                 "agent processes in the run (shoal run sets it): Ready waits until wired to all")
      ->check(shoal::cli::integer_in(0, shoal::kMaxScenarioRobots, "agent processes"));
  app.add_option("--run-global-writers", o.global_writers,
                 "agent processes with GroupInfo writers before Ready (shoal run sets it)")
      ->check(shoal::cli::integer_in(0, shoal::kMaxScenarioRobots, "agent processes"));
  shoal::add_discovery_options(app, o.dds);
  shoal::add_monitoring_options(app, o.dds);
  shoal::add_security_options(app, o.dds, shoal::keystore::kCoordinator);
  shoal::add_run_option(app, o.run, "default: the only run on the domain");
  app.add_option("--scenario-wait", o.scenario_wait_s, "seconds to wait for the simulator")
      ->check(shoal::cli::wait_seconds());
  app.add_option("--idle-timeout", o.idle_timeout_s, "seconds without a new tick before giving up")
      ->check(shoal::cli::wait_seconds());
  app.add_option("--log-level", log_level, "trace|debug|info|warn|error (default $SHOAL_LOG_LEVEL)")
      ->check(shoal::cli::log_level());
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return shoal::usage_exit(app, e);
  }
  shoal::setup_logging("shoal-coordinator", log_level);
  o.dds.domain = shoal::resolve_domain(domain, shoal::kDefaultDomain);
  try {
    shoal::CoordinatorNode node(o);
    const shoal::StopOnSignal on_signal([&] { node.stop(); });
    return node.run();
  } catch (const shoal::SeveralRuns& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const shoal::ScenarioInvalid& e) {
    spdlog::error("the simulator's scenario is invalid here:\n{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
