#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"

namespace shoal {

/// One troop of a scenario run alone, in-process (priority_check.h run_alone).
struct SoloRun {
  nlohmann::json report;  ///< its report (summary.makespan: when its last robot arrived)
  std::string recording;  ///< its recording.csv text (empty where only the report is kept)
};

/// The solo runs of a run's troops by troop id: made once per run and shared by
/// the priority figures and the troop costs, so no troop is run alone twice.
using SoloRuns = std::map<TroopId, SoloRun>;

}  // namespace shoal
