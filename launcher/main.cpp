// shoal: the launcher — run, validate, list, report.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <fstream>
#include <iostream>
#include <limits>

#include "cli_checks.h"
#include "compose_command.h"
#include "keys_command.h"
#include "monitor_command.h"
#include "paths.h"
#include "process_setup.h"
#include "report_reader.h"
#include "run_command.h"
#include "scenario/scenario_bounds.h"
#include "scenario/scenario_loader.h"
#include "shm_clean_command.h"
#include "sweep_command.h"

namespace {

constexpr std::uint64_t kMaxSeed = std::numeric_limits<std::uint64_t>::max();
// Bounds that catch a typo: far more threads than a machine has cores, far
// more DDS runs than a sweep's sample needs.
constexpr std::uint64_t kMaxJobs = 1024;
constexpr std::uint64_t kMaxConfirm = 1000;

int validate(const std::vector<std::string>& files) {
  int rc = 0;
  for (const auto& f : files) {
    const std::string path = shoal::resolve_scenario(f);
    try {
      const shoal::Scenario s = shoal::load_scenario_file(path);
      std::cout << path << ": ok (" << s.name << ", " << s.troops.size() << " troop(s), "
                << s.robot_count() << " robots)\n";
    } catch (const shoal::ScenarioInvalid& e) {
      std::cerr << e.what() << "\n";
      rc = 2;
    }
  }
  return rc;
}

int report(const std::string& dir) {
  std::ifstream f(dir + "/report.json");
  if (!f) {
    std::cerr << "shoal report: no report.json in " << dir << "\n";
    return 2;
  }
  return shoal::read_report(f, dir + "/report.json", std::cout, std::cerr);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shoal: runs troops of robots as DDS processes and keeps them from congesting"};
  app.require_subcommand(1);

  shoal::RunOptions ro;
  auto* run = app.add_subcommand("run", "run a scenario: simulator + one agent process per robot");
  run->add_option("scenario", ro.scenario,
                  "scenario file or built-in name (default: paper-head-on)");
  auto* mode = run->add_option("--mode", ro.mode, "lockstep (default) or realtime")
                   ->check(CLI::IsMember({"lockstep", "realtime"}));
  auto* rate =
      run->add_option("--rate", ro.rate_hz, "realtime tick rate (Hz, default 20)")
          ->check(shoal::cli::number_in(0, shoal::cli::kMaxRateHz, true, "a tick rate", "Hz"));
  run->add_option("--out", ro.out, "run folder (default runs/<scenario>-<timestamp>)");
  run->add_option("--domain", ro.domain,
                  "DDS domain id (default $SHOAL_DOMAIN, else the scenario's)")
      ->check(shoal::cli::domain_id());
  run->add_option("--robots-per-agent", ro.robots_per_agent, "robots hosted per agent process")
      ->check(shoal::cli::integer_in(1, shoal::kMaxTroopRobots, "robots per agent process"));
  run->add_flag("--agent-per-troop", ro.agent_per_troop, "one agent process per troop");
  run->add_option("--ready-timeout", ro.ready_timeout_s,
                  "seconds to wait for every process to start (default 60, plus 1 per agent "
                  "process beyond 20)")
      ->check(shoal::cli::wait_seconds());
  shoal::add_run_option(*run, ro.run, "default: one of its own");
  run->add_option("--discovery", ro.discovery,
                  "simple, server (a Fast DDS Discovery Server for the run) or auto (default: "
                  "server from " +
                      std::to_string(shoal::kServerFromProcesses) + " agent processes on)")
      ->check(CLI::IsMember({"simple", "server", "auto"}));
  auto* kill =
      run->add_option("--kill", ro.kills,
                      "ROBOT@SECONDS, coordinator@SECONDS or sim@SECONDS: kill -9 that robot's "
                      "agent (or the coordinator, or the simulator) once the run's clock (tick x "
                      "dt) reaches SECONDS");
  auto* stall = run->add_option(
      "--stall", ro.stalls,
      "ROBOT@SECONDS:DURATION or coordinator@SECONDS:DURATION: freeze that robot's agent (or the "
      "coordinator) with SIGSTOP once the run's clock reaches SECONDS, for DURATION wall-clock "
      "seconds, then SIGCONT it (repeatable)");
  run->add_option("--lose", ro.losses,
                  "ROBOT@TICK: declare that robot lost at tick TICK (before the tick's "
                  "RunStatus) and hear it no more, the same in-process and over DDS "
                  "(repeatable)");
  auto* delay = run->add_option("--tracking-delay", ro.tracking_delays,
                                "ROBOT=TICKS: delay that robot's pose");
  run->add_option("--loss-timeout", ro.loss_timeout_s, "seconds of silence before a robot is lost")
      ->check(shoal::cli::wait_seconds());
  run->add_option("--profile", ro.profile, "Fast DDS XML profiles file")->check(CLI::ExistingFile);
  run->add_option("--log-level", ro.log_level, "log level of the child processes")
      ->check(shoal::cli::log_level());
  run->add_flag("--quiet,-q", ro.quiet, "print nothing but errors");
  run->add_option("--strategy", ro.strategy, "lorenz (default), none or keep-right")
      ->check(CLI::IsMember({"lorenz", "none", "keep-right"}));
  run->add_option("--seed", ro.seed,
                  "overrides the scenario's seed (random_troops are drawn again from it)")
      ->check(shoal::cli::integer_in(0, kMaxSeed, "a seed"));
  run->add_flag("--no-coordinator", ro.no_coordinator,
                "never start shoal-coordinator: the leaders arbitrate by themselves");
  run->add_flag("--no-catch-up", ro.no_catch_up,
                "catch_up: false: no troop exceeds its cruise speed to make up time it lost");
  run->add_flag("--in-process", ro.in_process,
                "step the World and every robot's brain in this process, without DDS (and "
                "the coordinator's Arbiter, when one would run); lockstep only")
      // No process to kill, no clock to run by, no pose source to delay.
      ->excludes(kill)
      ->excludes(stall)
      ->excludes(mode)
      ->excludes(rate)
      ->excludes(delay);
  run->add_flag("--statistics", ro.statistics,
                "every process publishes Fast DDS statistics, for Fast DDS Monitor "
                "(docs/monitoring-fastdds.md)")
      ->excludes("--in-process");
  auto* secure = run->add_option("--secure", ro.secure,
                                 "DDS-Security: every process with its identity of keystore DIR "
                                 "(`shoal keys`); alone: a keystore made in the run folder")
                     ->expected(0, 1)
                     ->type_name("[DIR]")
                     ->excludes("--in-process");

  std::vector<std::string> files;
  auto* val = app.add_subcommand("validate", "check scenario files without running anything");
  val->add_option("files", files, "scenario files or built-in names")->required();

  shoal::SweepOptions so;
  auto* sweep = app.add_subcommand(
      "sweep",
      "every meeting angle x speed ratio x troop size x strategy, in-process, with a "
      "seeded sample confirmed through DDS processes");
  sweep->add_option("--out", so.out_dir,
                    "folder for sweep.md and sweep.json (default bench/results)");
  sweep->add_option("--jobs", so.jobs, "threads (default: one per core)")
      ->check(shoal::cli::integer_in(1, kMaxJobs, "threads"));
  sweep->add_option("--confirm", so.confirm, "cells re-run through DDS processes (default 9)")
      ->check(shoal::cli::integer_in(0, kMaxConfirm, "cells to confirm"));
  sweep->add_option("--domain", so.domain, "DDS domain of the confirmation runs")
      ->check(shoal::cli::domain_id());
  sweep->add_option("--seed", so.seed, "seed of the confirmation sample (default 42)")
      ->check(shoal::cli::integer_in(0, kMaxSeed, "a seed"));
  sweep->add_flag("--quick", so.quick, "90-degree steps and one speed ratio: a smoke test");
  sweep->add_flag("--no-catch-up", so.no_catch_up,
                  "catch_up: false in every cell: the cost of giving way, not made up");
  sweep->add_option("--only", so.only,
                    "regex on cell names (e.g. 'a90-r2.0-6x6-lorenz'): run only those cells, "
                    "print one line each, write no tables; exit 1 if one of them fails");
  sweep->add_option("--scenarios", so.scenarios, "write every cell's scenario YAML into DIR");

  shoal::MonitorOptions mo;
  auto* monitor = shoal::add_monitor_command(app, mo);

  auto* list = app.add_subcommand("list", "list the built-in scenarios");

  std::string dir;
  auto* rep = app.add_subcommand("report", "print the summary of a finished run");
  rep->add_option("run_folder", dir, "the run folder holding report.json")->required();

  shoal::KeysOptions ko;
  auto* keys = shoal::add_keys_command(app, ko);

  shoal::ComposeOptions co;
  auto* compose = shoal::add_compose_command(app, co);

  shoal::ShmCleanOptions sco;
  auto* shm_clean = shoal::add_shm_clean_command(app, sco);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return shoal::usage_exit(app, e);
  }
  // Each command reports the errors it expects; this is for the rest (a data
  // file missing from a moved installation, say): a message, never an abort.
  ro.secure_on = secure->count() > 0;
  try {
    if (*run) return shoal::run_scenario(ro);
    if (*keys) return shoal::keys_command(ko);
    if (*val) return validate(files);
    if (*sweep) return shoal::run_sweep(so);
    if (*list) {
      for (const auto& n : shoal::builtin_scenarios()) std::cout << n << "\n";
      return 0;
    }
    if (*rep) return report(dir);
    if (*compose) return shoal::compose_scenario(co);
    if (*monitor) return shoal::run_monitor(mo);
    if (*shm_clean) return shoal::shm_clean_command(sco);
  } catch (const std::exception& e) {
    std::cerr << "shoal " << app.get_subcommands().front()->get_name() << ": " << e.what() << "\n";
    return 2;
  }
  return 2;
}
