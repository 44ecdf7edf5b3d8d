// `shoal run`'s options (run_cli.h).
#include "run_cli.h"

#include <cstdint>
#include <string>

#include "cli_checks.h"
#include "participant.h"
#include "process_setup.h"
#include "scenario/scenario_bounds.h"

namespace shoal {
CLI::App* add_run_command(CLI::App& app, RunOptions& o) {
  auto* run = app.add_subcommand("run", "run a scenario: simulator + one agent process per robot");
  run->add_option("scenario", o.scenario,
                  "scenario file or built-in name (default: paper-head-on)");
  auto* mode = run->add_option("--mode", o.mode, "lockstep (default) or realtime")
                   ->check(CLI::IsMember({"lockstep", "realtime"}));
  auto* rate = run->add_option("--rate", o.rate_hz, "realtime tick rate (Hz, default 20)")
                   ->check(cli::number_in(0, cli::kMaxRateHz, true, "a tick rate", "Hz"));
  run->add_option("--out", o.out, "run folder (default runs/<scenario>-<timestamp>)");
  run->add_option("--domain", o.domain,
                  "DDS domain id (default $SHOAL_DOMAIN, else the scenario's)")
      ->check(cli::domain_id());
  run->add_option("--robots-per-agent", o.robots_per_agent, "robots hosted per agent process")
      ->check(cli::integer_in(1, kMaxTroopRobots, "robots per agent process"));
  run->add_flag("--agent-per-troop", o.agent_per_troop, "one agent process per troop");
  run->add_option("--ready-timeout", o.ready_timeout_s,
                  "seconds to wait for every process to start (default 60, plus 1 per agent "
                  "process beyond 20)")
      ->check(cli::wait_seconds());
  add_run_option(*run, o.run, "default: one of its own");
  run->add_option("--discovery", o.discovery,
                  "simple, server (a Fast DDS Discovery Server for the run) or auto (default: "
                  "server from " +
                      std::to_string(kServerFromProcesses) + " agent processes on)")
      ->check(CLI::IsMember({"simple", "server", "auto"}));
  auto* kill =
      run->add_option("--kill", o.kills,
                      "ROBOT@SECONDS, coordinator@SECONDS or sim@SECONDS: kill -9 that robot's "
                      "agent (or the coordinator, or the simulator) once the run's clock (tick x "
                      "dt) reaches SECONDS");
  auto* stall = run->add_option(
      "--stall", o.stalls,
      "ROBOT@SECONDS:DURATION or coordinator@SECONDS:DURATION: freeze that robot's agent (or the "
      "coordinator) with SIGSTOP once the run's clock reaches SECONDS, for DURATION wall-clock "
      "seconds, then SIGCONT it (repeatable)");
  run->add_option("--lose", o.losses,
                  "ROBOT@TICK: declare that robot lost at tick TICK (before the tick's "
                  "RunStatus) and hear it no more, the same in-process and over DDS "
                  "(repeatable)");
  auto* delay = run->add_option("--tracking-delay", o.tracking_delays,
                                "ROBOT=TICKS: delay that robot's pose");
  run->add_option("--loss-timeout", o.loss_timeout_s, "seconds of silence before a robot is lost")
      ->check(cli::wait_seconds());
  run->add_option("--profile", o.profile, "Fast DDS XML profiles file")->check(CLI::ExistingFile);
  run->add_option("--log-level", o.log_level, "log level of the child processes")
      ->check(cli::log_level());
  run->add_flag("--quiet,-q", o.quiet, "print nothing but errors");
  run->add_option("--strategy", o.strategy, "lorenz (default), none or keep-right")
      ->check(CLI::IsMember({"lorenz", "none", "keep-right"}));
  run->add_option("--seed", o.seed,
                  "overrides the scenario's seed (random_troops are drawn again from it)")
      ->check(cli::seed());
  run->add_flag("--no-coordinator", o.no_coordinator,
                "never start shoal-coordinator: the leaders arbitrate by themselves");
  run->add_flag("--no-catch-up", o.no_catch_up,
                "catch_up: false: no troop exceeds its cruise speed to make up time it lost");
  run->add_flag("--in-process", o.in_process,
                "step the World and every robot's brain in this process, without DDS (and "
                "the coordinator's Arbiter, when one would run); lockstep only")
      // No process to kill, no clock to run by, no pose source to delay.
      ->excludes(kill)
      ->excludes(stall)
      ->excludes(mode)
      ->excludes(rate)
      ->excludes(delay);
  run->add_flag("--statistics", o.statistics,
                "every process publishes Fast DDS statistics, for Fast DDS Monitor "
                "(docs/monitoring-fastdds.md)")
      ->excludes("--in-process");
  run->add_option("--secure", o.secure,
                  "DDS-Security: every process with its identity of keystore DIR "
                  "(`shoal keys`); alone: a keystore made in the run folder")
      ->expected(0, 1)
      ->type_name("[DIR]")
      ->excludes("--in-process");
  return run;
}

void finish_run_options(const CLI::App& run, RunOptions& o) {
  o.secure_on = run.get_option("--secure")->count() > 0;
}

}  // namespace shoal
