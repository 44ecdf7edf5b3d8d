#pragma once
// The sweep's results: a line per cell, and the tables written to sweep.md
// and sweep.json.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "sweep_cell.h"
#include "sweep_command.h"
#include "sweep_many.h"

namespace shoal::sweep {

void print_cell(std::ostream& os, const Cell& c);

// The many-troop cells' results, for their tables (sweep_many.h).
std::vector<ManyTroopsResult> many_results(const std::vector<Cell>& cells);

/// How the sweep ran, for the tables' header and meta.
struct SweepRun {
  double seconds = 0;
  unsigned jobs = 0;
  std::size_t solo_scenarios = 0;
  std::vector<double> ratios;  ///< the speed ratios swept
  int step = 15;               ///< degrees between meeting angles
};

/// Writes o.out_dir/sweep.json and sweep.md, and prints the strategies' table.
void write_tables(const std::vector<Cell>& cells, const nlohmann::json& confirmations,
                  const SweepRun& run, const SweepOptions& o);

}  // namespace shoal::sweep
