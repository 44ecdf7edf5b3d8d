#include "sim_command_line.h"

#include <spdlog/spdlog.h>

#include <cstdio>

#include "cli_checks.h"
#include "keystore.h"
#include "run_id.h"
#include "scenario/scenario_loader.h"
#include "security_options.h"
#include "tracking_delay.h"
#include "wire_limits.h"

namespace shoal {
namespace {

// What the run does, and the faults it stages.
void add_run_options(CLI::App& app, SimOptions& o, std::string& mode,
                     std::vector<std::string>& delays, std::vector<std::string>& losses) {
  app.add_option("--mode", mode, "lockstep (default) or realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--rate", o.rate_hz, "realtime tick rate (Hz)")
      ->check(cli::number_in(0, cli::kMaxRateHz, true, "a tick rate", "Hz"));
  app.add_option("--ready-timeout", o.ready_timeout_s, "seconds to wait for every agent")
      ->check(cli::wait_seconds());
  app.add_option("--loss-timeout", o.loss_timeout_s, "seconds of silence before a robot is lost")
      ->check(cli::wait_seconds());
  app.add_option("--tracking-delay", delays, "ROBOT=TICKS: report ROBOT's pose TICKS ticks late");
  add_run_option(app, o.run_id, "default: one of its own");
  app.add_option("--mark-at", o.marks_s,
                 "SECONDS: print 'mark: SECONDS' once the run's clock reaches it (repeatable)")
      ->check(cli::number_in(0, cli::kMaxWaitSeconds, false, "seconds on the run's clock", ""));
  app.add_option("--lose", losses,
                 "ROBOT@TICK: declare ROBOT lost at tick TICK (before that tick's RunStatus) "
                 "and hear its commands no more (repeatable)");
  app.add_flag("--coordinator", o.coordinator,
               "a shoal-coordinator takes part: wait for its Ready");
}

}  // namespace

SimCommandLine sim_command_line(int argc, char** argv) {
  CLI::App app{
      "shoal-sim: steps the World, publishes every robot's state, collects the agents'\n"
      "wheel commands, records every tick and writes the run report."};
  SimCommandLine cl;
  SimOptions& o = cl.options;
  std::string mode = "lockstep";
  std::vector<std::string> delays;
  app.add_option("--scenario", o.scenario_file, "scenario YAML")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--out", o.out_dir, "run folder for report.json, recording.csv, trajectories.svg");
  add_domain_option(app, cl.domain, "the scenario's");
  add_run_options(app, o, mode, delays, cl.losses);
  app.add_option("--profile", o.dds.profile_file, "Fast DDS XML profiles file")
      ->check(CLI::ExistingFile);
  add_discovery_options(app, o.dds);
  add_monitoring_options(app, o.dds);
  add_security_options(app, o.dds, keystore::kSimulator);
  add_log_level_option(app, cl.log_level);
  cl.exit = parse_command_line(app, argc, argv, [&] {
    try {
      o.tracking_delay = run::parse_tracking_delays(delays, nullptr);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError(e.what());
    }
  });
  o.mode = mode == "realtime" ? run::Mode::realtime : run::Mode::lockstep;
  return cl;
}

namespace {

// 0 when the flags fit scenario `s`, else 2 (said on stderr).
int check_against(SimCommandLine& cl, const Scenario& s) {
  SimOptions& o = cl.options;
  for (const auto& [robot, ticks] : o.tracking_delay)
    if (!s.troop_of(robot)) {
      spdlog::error("--tracking-delay: robot {} is not in scenario {}", robot, s.name);
      return 2;
    }
  try {
    o.losses = run::parse_losses(cl.losses, s);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "shoal-sim: %s\n", e.what());
    return 2;
  }
  if (const auto e = watchdog_range_error(o.scenario_file, s.command_watchdog, o.loss_timeout_s);
      !e.empty()) {
    std::fprintf(stderr, "shoal-sim: %s\n", e.c_str());
    return 2;
  }
  return 0;
}

}  // namespace

int run_simulator(SimCommandLine& cl) {
  SimOptions& o = cl.options;
  try {
    const std::string text = read_text_file(o.scenario_file);
    if (text.size() > wire::kMaxScenarioText) {
      spdlog::error("{}: {} bytes; a scenario file must be at most {} bytes", o.scenario_file,
                    text.size(), wire::kMaxScenarioText);
      return 2;
    }
    if (o.run_id.empty()) o.run_id = new_run_id();
    Scenario s = parse_scenario(text, o.scenario_file);
    if (const int rc = check_against(cl, s)) return rc;
    o.dds.domain = resolve_domain(cl.domain, s.domain);
    SimNode node(o, std::move(s), text);
    const StopOnSignal on_signal([&] { node.stop(); });
    return node.run();
  } catch (const ScenarioInvalid& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}

}  // namespace shoal
