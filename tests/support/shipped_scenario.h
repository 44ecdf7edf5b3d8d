#pragma once
// A scenario the repository ships (scenarios/NAME.yaml), loaded as `shoal run
// NAME` loads it: for tests that link shoal::core and are built with
// SHOAL_SOURCE_DIR.
#include <string>

#include "scenario/scenario_loader.h"

namespace shoal::test {

inline Scenario shipped_scenario(const std::string& name) {
  return load_scenario_file(std::string(SHOAL_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}

}  // namespace shoal::test
