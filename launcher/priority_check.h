#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"
#include "solo_run.h"

namespace shoal {

/// One troop of a scenario run alone, in-process: every other troop removed,
/// the rest of the scenario as it is (no coordinator: one troop has no cluster).
SoloRun run_alone(const Scenario& s, TroopId troop);
/// Every troop of s run alone, once.
SoloRuns run_each_alone(const Scenario& s);

/// The priority troop must not notice the other troop (docs/method.md
/// "Priority": it never changes what it does). This compares the priority troop of the run's
/// first decision with its run alone (in `solos`), and adds to report["summary"]:
/// `priority_troop`, `priority_deviation` (m: the largest distance, over its
/// robots and every tick, between where each robot is in the run and where it
/// is alone) and `priority_delay` (ticks: its arrival in the run minus alone).
/// They are null when no troop took priority (or it has no solo run).
void add_priority_figures(nlohmann::json& report, const std::string& recording_csv,
                          const SoloRuns& solos);

/// What `shoal run` adds to a finished run's report: every troop run alone
/// once, then the priority figures above and each troop's cost (troop_cost.h).
void add_solo_figures(nlohmann::json& report, const Scenario& s, const std::string& recording_csv);

}  // namespace shoal
