#pragma once
#include <nlohmann/json.hpp>

#include "run_support.h"

namespace shoal::test {

/// The arbitration history with `decided_by` left out (the coordinator's and
/// the fallback's decisions compare equal then).
nlohmann::json without_decided_by(nlohmann::json arbitrations);

/// Whether a shoal-coordinator process took part in the run.
bool has_coordinator_process(const nlohmann::json& report);

/// Every robot arrived, 0 collisions, troops kept 2 r + 0.02 m apart, and
/// every robot centre stayed inside its troop's claim.
void expect_all_arrived_safely(const RunResult& r);

}  // namespace shoal::test
