// `shoal sweep`'s options (sweep_cli.h).
#include "sweep_cli.h"

#include <cstdint>

#include "cli_checks.h"

namespace shoal {
namespace {

// Bounds that catch a typo: far more threads than a machine has cores, far
// more DDS runs than a sweep's sample needs.
constexpr std::uint64_t kMaxJobs = 1024;
constexpr std::uint64_t kMaxConfirm = 1000;

}  // namespace

CLI::App* add_sweep_command(CLI::App& app, SweepOptions& o) {
  auto* sweep = app.add_subcommand(
      "sweep",
      "every meeting angle x speed ratio x troop size x strategy, in-process, with a "
      "seeded sample confirmed through DDS processes");
  sweep->add_option("--out", o.out_dir,
                    "folder for sweep.md and sweep.json (default bench/results)");
  sweep->add_option("--jobs", o.jobs, "threads (default: one per core)")
      ->check(cli::integer_in(1, kMaxJobs, "threads"));
  sweep->add_option("--confirm", o.confirm, "cells re-run through DDS processes (default 9)")
      ->check(cli::integer_in(0, kMaxConfirm, "cells to confirm"));
  sweep->add_option("--domain", o.domain, "DDS domain of the confirmation runs")
      ->check(cli::domain_id());
  sweep->add_option("--seed", o.seed, "seed of the confirmation sample (default 42)")
      ->check(cli::seed());
  sweep->add_flag("--quick", o.quick, "90-degree steps and one speed ratio: a smoke test");
  sweep->add_flag("--no-catch-up", o.no_catch_up,
                  "catch_up: false in every cell: the cost of giving way, not made up");
  sweep->add_option("--only", o.only,
                    "regex on cell names (e.g. 'a90-r2.0-6x6-lorenz'): run only those cells, "
                    "print one line each, write no tables; exit 1 if one of them fails");
  sweep->add_option("--scenarios", o.scenarios, "write every cell's scenario YAML into DIR");
  return sweep;
}

}  // namespace shoal
