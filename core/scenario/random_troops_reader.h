#pragma once
// A scenario's `random_troops` section read and checked, and its troops drawn
// (internal to core/scenario; the drawing itself is random_troops.h).
#include "scenario/scenario.h"
#include "scenario/troop_reader.h"
#include "scenario/yaml_checks.h"

namespace shoal::scenario_yaml {

/// The troops drawn from the seed (random_troops.h), once every parameter is
/// valid and `troops` is not given as well.
void read_random_troops(Checker& c, TroopContext& ctx, const Value& v, bool troops_given,
                        Scenario* s);

}  // namespace shoal::scenario_yaml
