#pragma once
// A troop's formation geometry checked as the loader reports it (internal to
// core/scenario): shared by troops written out and drawn ones.
#include <vector>

#include "scenario/scenario.h"
#include "scenario/yaml_checks.h"

namespace shoal::scenario_yaml {

/// Formation geometry: no two robots' axles closer than 2 r + 2 d_avoid, and
/// everyone connected to the leader under proximity circles of radius r_p.
/// slots_at[k] locates slot k (custom) or is empty (named shapes: `shape_at`).
void check_geometry(Checker& c, const Scenario& s, const TroopSpec& t, const Value& shape_at,
                    const std::vector<Value>& slots_at, const Value& slots_list);

}  // namespace shoal::scenario_yaml
