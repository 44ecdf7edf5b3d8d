// shoal-agent: one robot (or, with --robots, several) as a DDS participant.
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <cstdint>
#include <limits>

#include "agent_node.h"
#include "cli_checks.h"
#include "keystore.h"
#include "process_setup.h"
#include "scenario/scenario_bounds.h"
#include "scenario/scenario_loader.h"
#include "scenario_wait.h"
#include "security_options.h"

namespace {
constexpr std::uint64_t kMaxRobotId = std::numeric_limits<std::uint32_t>::max();
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "shoal-agent: runs one robot's controller (or several, with --robots) over DDS.\n"
      "It needs nothing but its robot id: the scenario comes from the simulator."};
  shoal::AgentOptions o;
  std::vector<std::uint32_t> robots;
  std::uint32_t robot = 0;
  int domain = -1;
  std::string log_level;
  auto* one = app.add_option("--robot", robot, "the robot this process runs")
                  ->check(shoal::cli::integer_in(1, kMaxRobotId, "a robot id"));
  auto* many = app.add_option("--robots", robots, "several robots on one participant (comma list)")
                   ->delimiter(',')
                   ->check(shoal::cli::integer_in(1, kMaxRobotId, "a robot id"))
                   ->excludes(one);
  app.add_option("--domain", domain, "DDS domain id (default $SHOAL_DOMAIN, else 42)")
      ->check(shoal::cli::domain_id());
  app.add_option("--scenario", o.scenario_file, "check the simulator's scenario against this file")
      ->check(CLI::ExistingFile);
  app.add_option("--profile", o.dds.profile_file, "Fast DDS XML profiles file")
      ->check(CLI::ExistingFile);
  app.add_option("--run-agents", o.peers.agents,
                 "agent processes in the run (shoal run sets it): Ready waits until wired to all")
      ->check(shoal::cli::integer_in(0, shoal::kMaxScenarioRobots, "agent processes"));
  app.add_option("--troop-agents", o.peers.troop_hosts,
                 "agent processes hosting this agent's troop (shoal run sets it)")
      ->check(shoal::cli::integer_in(0, shoal::kMaxTroopRobots, "agent processes"));
  app.add_option("--run-global-writers", o.peers.global_writers,
                 "agent processes with GroupInfo writers before Ready (shoal run sets it)")
      ->check(shoal::cli::integer_in(0, shoal::kMaxScenarioRobots, "agent processes"));
  app.add_flag("--run-coordinator", o.peers.coordinator,
               "a shoal-coordinator takes part (shoal run sets it)");
  shoal::add_discovery_options(app, o.dds);
  shoal::add_monitoring_options(app, o.dds);
  shoal::add_security_options(app, o.dds, "");
  shoal::add_run_option(app, o.run, "default: the only run on the domain");
  app.add_option("--scenario-wait", o.scenario_wait_s, "seconds to wait for the simulator")
      ->check(shoal::cli::wait_seconds());
  app.add_option("--idle-timeout", o.idle_timeout_s, "seconds without progress before giving up")
      ->check(shoal::cli::wait_seconds());
  app.add_option("--log-level", log_level, "trace|debug|info|warn|error (default $SHOAL_LOG_LEVEL)")
      ->check(shoal::cli::log_level());
  try {
    app.parse(argc, argv);
    if (one->count() == 0 && many->count() == 0) throw CLI::RequiredError("--robot or --robots");
  } catch (const CLI::ParseError& e) {
    return shoal::usage_exit(app, e);
  }
  shoal::setup_logging("shoal-agent", log_level);
  o.robots = many->count() ? robots : std::vector<std::uint32_t>{robot};
  shoal::default_identity(o.dds, shoal::keystore::robots_identity(o.robots));
  o.dds.domain = shoal::resolve_domain(domain, shoal::kDefaultDomain);
  try {
    shoal::AgentNode node(o);
    const shoal::StopOnSignal on_signal([&] { node.stop(); });
    return node.run();
  } catch (const shoal::AgentUsageError& e) {
    spdlog::error("{}", e.what());
    return 2;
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
