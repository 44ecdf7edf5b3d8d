#pragma once
// A scenario's name, its clock (dt, time_limit) and its totals (robots and
// troops in all), checked against scenario_bounds.h (internal to core/scenario).
#include "scenario/scenario.h"
#include "scenario/yaml_checks.h"

namespace shoal::scenario_yaml {

/// name: a non-empty string of at most kMaxScenarioNameLength characters.
void read_name(Checker& c, const MapReader& m, Scenario* s);
/// dt in [kMinDt, kMaxDt], time_limit in (0, kMaxTimeLimit] and at least one tick.
void read_clock(Checker& c, const MapReader& m, Scenario* s);
/// The troops read, within kMaxScenarioRobots; reported at `at` (their section).
void check_totals(Checker& c, const Value& at, const Scenario& s);

}  // namespace shoal::scenario_yaml
