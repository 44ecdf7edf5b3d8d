#pragma once
// What meeting another troop cost each troop: time, path and heading, against
// the same troop run alone (docs/report.md "Figures `shoal run` adds").
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "solo_run.h"

namespace shoal {

/// Adds to a run's report, from its recording.csv text and each troop's solo
/// report (solos[id].report; the solo recordings are not read):
/// - `troops[].delay` (s): its arrival (its last robot's) minus its arrival
///   alone, a robot lost in either run left out of both; null when it did not
///   arrive in either run, or has no solo run;
/// - `robots[].extra_path` (m): path_length minus path_length alone; null
///   unless the robot arrived in both runs;
/// - `troops[].extra_path` (m): the median of its robots' (null when none);
/// - `troops[].max_turn_back` (degrees): the largest |theta - route heading|
///   of any of its robots at any tick of a bypass, from each `bifurcation`
///   phase to the next phase that is neither bifurcation nor unification (to
///   the end of the recording when none comes); ticks standing still count,
///   lost robots' do not; a single lobe is a bypass too; 0 for a troop
///   that never enters bifurcation (one that yields);
/// - `summary.max_delay` (null when no troop has a delay), `summary.max_turn_back`.
void add_troop_costs(nlohmann::json& report, const Scenario& s, const std::string& recording_csv,
                     const SoloRuns& solos);

/// The median (the mean of the middle two of an even count); NaN when empty.
double median_value(std::vector<double> values);

}  // namespace shoal
