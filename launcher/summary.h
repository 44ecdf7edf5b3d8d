#pragma once
#include <nlohmann/json.hpp>
#include <ostream>

namespace shoal {

/// The table `shoal run` and `shoal report` print: one row per robot, then the run's summary.
void print_summary(std::ostream& out, const nlohmann::json& report);

/// True when the report says the run succeeded: every robot arrived, no collision.
bool report_succeeded(const nlohmann::json& report);

}  // namespace shoal
