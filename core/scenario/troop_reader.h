#pragma once
// A scenario's troops, written out (`troops`) or laid out (`generate`), read
// and checked one by one (internal to core/scenario).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/scenario_sections.h"
#include "scenario/yaml_checks.h"

namespace shoal::scenario_yaml {

/// Where an id was first seen, to name it in a duplicate's error.
struct FirstSeen {
  std::string path;
  int line = 0;
};

/// What reading one troop needs from the rest of the file: the scenario's
/// parameters, which of them are valid, and the ids taken so far.
struct TroopContext {
  const Scenario* s = nullptr;
  Validity ok;
  std::map<std::uint64_t, FirstSeen> troop_ids, robot_ids;
};

void read_troop(Checker& c, TroopContext& ctx, const Value& v, TroopSpec* t);
void read_troops(Checker& c, TroopContext& ctx, const Value& v, std::vector<TroopSpec>* troops);

/// The generated troops (scenario_generator.h), read like written ones. Once
/// a troop of a block has errors the block's other troops are not read: they
/// share its keys and would repeat them.
void read_generate(Checker& c, TroopContext& ctx, const Value& v, bool random_given,
                   std::vector<TroopSpec>* troops);

}  // namespace shoal::scenario_yaml
