#pragma once
#include <string>

namespace shoal {

struct SweepOptions {
  std::string out_dir = "bench/results";  ///< writes sweep.md and sweep.json there
  unsigned jobs = 0;                      ///< 0: one per core
  unsigned confirm = 9;                   ///< cells re-run through DDS processes
  int domain = -1;                        ///< first DDS domain of the confirmation runs
  std::uint64_t seed = 42;                ///< picks the confirmation sample
  bool quick = false;                     ///< 90-degree steps and one ratio: a smoke test
  bool no_catch_up = false;               ///< `catch_up: false` in every cell
  std::string only;       ///< ECMAScript regex on cell names: run just those, print a line each
  std::string scenarios;  ///< when set, write each cell's scenario YAML into this folder
};

/// `shoal sweep`: every meeting angle from 0 to 345 degrees in 15-degree steps x
/// speed ratios {0.5, 1, 2} x troop sizes {3+4, 6+6} x every strategy, run
/// in-process over the machine's cores, a seeded sample re-run through DDS
/// processes to confirm equal reports, and a table per strategy. Returns 0 when
/// the sweep ran and every confirmation matched (whatever the rates say); with
/// `only`, 0 when every selected cell that ran succeeded.
int run_sweep(const SweepOptions& o);

}  // namespace shoal
