#pragma once
// What the meeting cost the non-priority troop in the sweep's two-troop
// cells (troop_cost.h): per cell, and per size, speed ratio and strategy.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sweep_cell.h"

namespace shoal::sweep {

/// The non-priority troop's figures in one two-troop cell's report.
struct NonPriorityCost {
  TroopId troop = 0;
  std::optional<double> delay;       ///< s; unset: it did not arrive, in the cell or alone
  std::optional<double> extra_path;  ///< m, its robots' median; unset as delay
  double max_turn_back = 0;          ///< degrees
  /// m: the largest apogee_error of its lobes' flocks; unset without a flock
  std::optional<double> apogee_error;
};
/// Unset unless the cell ran and one of its troops took priority
/// (summary.priority_troop): the other one is the non-priority troop.
std::optional<NonPriorityCost> non_priority_cost(const Cell& c);

/// One row per size (3+4, 6+6) and speed ratio, over the two-troop cells of
/// strategy st that ran: `sizes`, `ratio`, `cells`, `no_priority` (cells
/// where no troop took priority: left out), `not_arrived` (the non-priority
/// troop did not arrive, in the cell or alone: left out of delay and extra
/// path), `median_delay`, `max_delay`, `median_extra_path` (over the cells
/// where it arrived), `median_max_turn_back`, `max_turn_back` (over every cell
/// with a priority troop); figures null when no cell gives one.
nlohmann::json non_priority_rows(const std::vector<Cell>& cells, Strategy st,
                                 const std::vector<double>& ratios);

/// The sweep.md section: rows of every strategy (sweep.json's
/// strategies[st].non_priority) but those with no cell; empty when no
/// two-troop cell ran.
std::string non_priority_markdown(const nlohmann::json& strategies);

}  // namespace shoal::sweep
