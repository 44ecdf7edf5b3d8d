#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"

namespace shoal {

/// One troop of a scenario run alone, in-process: every other troop removed,
/// the rest of the scenario as it is (no coordinator: one troop has no cluster).
struct SoloRun {
  nlohmann::json report;  ///< its report (summary.makespan: when its last robot arrived)
  std::string recording;  ///< its recording.csv text
};
SoloRun run_alone(const Scenario& s, TroopId troop);

/// The priority troop must not notice the other troop (ALGORITHM.md section 5:
/// it never changes its behaviour). This runs the priority troop of the run's
/// first decision alone, in-process, and adds to report["summary"]:
/// `priority_troop`, `priority_deviation` (m: the largest distance, over its
/// robots and every tick, between where each robot is in the run and where it
/// is alone) and `priority_delay` (ticks: its arrival in the run minus alone).
/// They are null when no troop took priority.
void add_priority_figures(nlohmann::json& report, const Scenario& s,
                          const std::string& recording_csv);

}  // namespace shoal
