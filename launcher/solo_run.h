#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"

namespace shoal {

/// One troop of a scenario run alone, in-process (priority_check.h run_alone).
struct SoloRun {
  /// its report (summary.makespan: when its last robot arrived). Null, spelled
  /// out: json's own default constructor is noexcept over one that may throw,
  /// which would make SoloRun's noexcept too (bugprone-exception-escape).
  nlohmann::json report{nlohmann::json::value_t::null};
  std::string recording;  ///< its recording.csv text (empty where only the report is kept)
};

/// The solo runs of a run's troops by troop id: made once per run and shared by
/// the priority figures and the troop costs, so no troop is run alone twice.
using SoloRuns = std::map<TroopId, SoloRun>;

}  // namespace shoal
