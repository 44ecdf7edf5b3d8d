// shoal-sim: the World, the clock and the failure detector of a run.
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "cli_checks.h"
#include "keystore.h"
#include "process_setup.h"
#include "run_id.h"
#include "scenario/scenario_loader.h"
#include "security_options.h"
#include "sim_node.h"
#include "tracking_delay.h"
#include "wire_limits.h"

int main(int argc, char** argv) {
  CLI::App app{
      "shoal-sim: steps the World, publishes every robot's state, collects the agents'\n"
      "wheel commands, records every tick and writes the run report."};
  shoal::SimOptions o;
  int domain = -1;
  std::string mode = "lockstep", log_level;
  std::vector<std::string> delays, losses;
  app.add_option("--scenario", o.scenario_file, "scenario YAML")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--out", o.out_dir, "run folder for report.json, recording.csv, trajectories.svg");
  app.add_option("--domain", domain, "DDS domain id (default $SHOAL_DOMAIN, else the scenario's)")
      ->check(shoal::cli::domain_id());
  app.add_option("--mode", mode, "lockstep (default) or realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--rate", o.rate_hz, "realtime tick rate (Hz)")
      ->check(shoal::cli::number_in(0, shoal::cli::kMaxRateHz, true, "a tick rate", "Hz"));
  app.add_option("--ready-timeout", o.ready_timeout_s, "seconds to wait for every agent")
      ->check(shoal::cli::wait_seconds());
  app.add_option("--loss-timeout", o.loss_timeout_s, "seconds of silence before a robot is lost")
      ->check(shoal::cli::wait_seconds());
  app.add_option("--tracking-delay", delays, "ROBOT=TICKS: report ROBOT's pose TICKS ticks late");
  shoal::add_run_option(app, o.run_id, "default: one of its own");
  app.add_option("--mark-at", o.marks_s,
                 "SECONDS: print 'mark: SECONDS' once the run's clock reaches it (repeatable)")
      ->check(shoal::cli::number_in(0, shoal::cli::kMaxWaitSeconds, false,
                                    "seconds on the run's clock", ""));
  app.add_option("--lose", losses,
                 "ROBOT@TICK: declare ROBOT lost at tick TICK (before that tick's RunStatus) "
                 "and hear its commands no more (repeatable)");
  app.add_flag("--coordinator", o.coordinator,
               "a shoal-coordinator takes part: wait for its Ready");
  app.add_option("--profile", o.dds.profile_file, "Fast DDS XML profiles file")
      ->check(CLI::ExistingFile);
  shoal::add_discovery_options(app, o.dds);
  shoal::add_monitoring_options(app, o.dds);
  shoal::add_security_options(app, o.dds, shoal::keystore::kSimulator);
  app.add_option("--log-level", log_level, "trace|debug|info|warn|error (default $SHOAL_LOG_LEVEL)")
      ->check(shoal::cli::log_level());
  try {
    app.parse(argc, argv);
    try {
      o.tracking_delay = shoal::run::parse_tracking_delays(delays, nullptr);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError(e.what());
    }
  } catch (const CLI::ParseError& e) {
    return shoal::usage_exit(app, e);
  }
  shoal::setup_logging("shoal-sim", log_level);
  o.mode = mode == "realtime" ? shoal::run::Mode::realtime : shoal::run::Mode::lockstep;
  try {
    const std::string text = shoal::read_text_file(o.scenario_file);
    if (text.size() > shoal::wire::kMaxScenarioText) {
      spdlog::error("{}: {} bytes; a scenario file must be at most {} bytes", o.scenario_file,
                    text.size(), shoal::wire::kMaxScenarioText);
      return 2;
    }
    if (o.run_id.empty()) o.run_id = shoal::new_run_id();
    shoal::Scenario s = shoal::parse_scenario(text, o.scenario_file);
    for (const auto& [robot, ticks] : o.tracking_delay)
      if (!s.troop_of(robot)) {
        spdlog::error("--tracking-delay: robot {} is not in scenario {}", robot, s.name);
        return 2;
      }
    try {
      o.losses = shoal::run::parse_losses(losses, s);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "shoal-sim: %s\n", e.what());
      return 2;
    }
    if (const auto e =
            shoal::watchdog_range_error(o.scenario_file, s.command_watchdog, o.loss_timeout_s);
        !e.empty()) {
      std::fprintf(stderr, "shoal-sim: %s\n", e.c_str());
      return 2;
    }
    o.dds.domain = shoal::resolve_domain(domain, s.domain);
    shoal::SimNode node(o, std::move(s), text);
    const shoal::StopOnSignal on_signal([&] { node.stop(); });
    return node.run();
  } catch (const shoal::ScenarioInvalid& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
