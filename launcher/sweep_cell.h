#pragma once
// One cell of `shoal sweep`: two troops meeting at an angle, or many seeded
// random troops; built as a scenario, classified, run in-process and judged.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <tuple>

#include "method/lorenz.h"
#include "scenario/scenario.h"
#include "solo_run.h"

namespace shoal::sweep {

// Cells left out of the rates: straight lines that never meet, troops that
// start inside each other's clearance, and targets that ask two robots of
// different troops to park touching each other.
enum class Status { run, no_meeting, degenerate, conflicting_targets };

const char* status_name(Status s);

struct Cell {
  int angle_deg = 0;
  double ratio = 1;  // v_A / v_B
  int n_a = 3, n_b = 4;
  Strategy strategy = Strategy::lorenz;
  int troops = 2;  // more than two: seeded random starts and targets (sweep_many.h)
  unsigned seed = 0;
  bool coordinator = false;  // hosts the coordinator's Arbiter
  std::size_t rejected = 0;  // more than two: the generator's rejected draws
  std::string recording_digest;
  Status status = Status::run;
  std::string name, yaml;
  // more than two: the longest of its troops' times alone (set before it runs;
  // unset when one of them does not arrive alone)
  std::optional<double> longest_solo;
  std::string solo_error;  // what running them alone raised
  // results
  bool success = false, deadlock = false;
  nlohmann::json report{nlohmann::json::value_t::null};  // as SoloRun::report (solo_run.h)
  std::string error;
};

/// A two-troop cell's name and YAML from its angle, ratio, sizes and strategy.
void build_cell(Cell& c);
/// Runs the cell in-process and fills in its results (or its error). A
/// two-troop cell runs its troops alone for the priority figures and troop
/// costs; a many-troop cell takes its troops' solo reports from `solos` for
/// the costs (none without them).
void run_cell(Cell& c, const SoloRuns* solos = nullptr);

// The troops of a many-troop cell alone (longest_solo), shared by the cells
// that draw the same troops and run them with the same strategy.
using SoloKey = std::tuple<int, unsigned, Strategy>;
SoloKey solo_key(const Cell& c);
struct Solo {
  std::string name, yaml;  // of one of those cells
  std::optional<double> longest;
  std::string error;
  SoloRuns runs;  // each troop's report, reduced to its robots (no recording)
};
void run_solo(Solo& solo);

Sector cell_sector(const Cell& c);

// A many-troop cell's makespan over the longest of its troops' times alone;
// nullopt unless every robot arrived, in the cell and alone.
std::optional<double> makespan_over_solo(const Cell& c);

}  // namespace shoal::sweep
