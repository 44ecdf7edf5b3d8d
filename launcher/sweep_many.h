#pragma once
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/sweep_scenarios.h"

namespace shoal {

/// The sweep's cells with more than two troops: N troops of three
/// robots with seeded random starts and targets (the generator of
/// scenarios/eight-random.yaml) across a 4 m x 4 m arena, 5 m x 5 m for 12
/// troops, run in-process: lorenz with the coordinator's Arbiter and without
/// it (the leaders arbitrating among themselves), and none.
inline constexpr int kManyTroops[] = {3, 4, 6, 8, 12};
inline constexpr unsigned kManySeeds = 100;
/// Success in a many-troop cell also asks the troops to keep this much more
/// than 2 body radii between any two robots of different troops (m).
inline constexpr double kManyInterTroopMargin = 0.02;

struct ManyTroopsResult {
  int troops = 0;
  unsigned seed = 0;
  Strategy strategy = Strategy::lorenz;
  bool coordinator = false;
  std::string recording_digest;  ///< of recording.csv: equal runs move alike
  bool ran = false;              ///< false: the cell raised an error
  /// Every robot arrived, 0 collisions, robots of different troops never
  /// closer than 2 body radii + kManyInterTroopMargin, no deadlock.
  bool success = false, deadlock = false;
  std::uint64_t collisions = 0;
  std::size_t arrived = 0, robots = 0;
  std::size_t rejected = 0;  ///< draws the generator rejected for this seed
  /// summary.makespan over the longest of the troops' solo times (each troop
  /// alone, in-process); unset when not every robot arrived, in the cell or alone.
  std::optional<double> makespan_over_solo;
  /// summary.claim_violations, when the report has it.
  std::optional<std::int64_t> claim_violations;
};

/// Per troop count, strategy and coordinator: cells, successes, collisions,
/// deadlocks, robots arrived, rejected draws, the median and maximum of
/// makespan over the longest solo time, claim violations (null when no report
/// has them); and how many seeds moved alike with and without the coordinator.
nlohmann::json many_troops_json(const std::vector<ManyTroopsResult>& results);
/// The sweep.md section: one row per troop count and strategy (lorenz with and
/// without the coordinator, none).
std::string many_troops_markdown(const std::vector<ManyTroopsResult>& results);

}  // namespace shoal
