#pragma once
#include <string>
#include <vector>

namespace shoal {

/// The folder holding this executable (and shoal-sim, shoal-agent beside it).
std::string executable_dir();
/// Built-in scenarios: $SHOAL_SCENARIOS, else $SHOAL_DATA_DIR/scenarios, else
/// ../share/shoal/scenarios beside this executable (comm/data_dirs.h).
std::string scenarios_dir();
/// A path as given, or a built-in scenario's name ("one-troop" or "one-troop.yaml").
std::string resolve_scenario(const std::string& name_or_path);
/// The scenario `shoal run` uses with no argument.
std::string default_scenario();
/// Built-in scenario names, sorted.
std::vector<std::string> builtin_scenarios();

}  // namespace shoal
