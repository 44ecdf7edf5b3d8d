#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "world/formation_tracker.h"
#include "world/recording.h"
#include "world/world.h"

namespace shoal {

/// report.json's schema. Version 2 added summary.claims, summary.claim_violations,
/// the `claims` file and the recording's schema line. Version 3 judges the
/// committed claims (version 2: the nominal ones) and adds
/// summary.claims.nominal_conflicts, summary.held_ticks and troops[].held_ticks.
/// `shoal report` reads all three.
inline constexpr const char* kReportSchema = "shoal.report/3";

/// How a run ended.
enum class EndReason { all_settled, time_limit, agents_gone, interrupted };
const char* to_string(EndReason r);

/// The deterministic part of report.json (docs/report.md): everything but
/// `wall_clock` and `meta`, which the caller adds (they depend on the machine
/// and the moment). Two lockstep runs of one scenario give equal objects.
nlohmann::json build_report(const Scenario& s, const std::string& scenario_hash,
                            const std::string& mode, const World& w,
                            const FormationTracker& formation, const Recording& rec, EndReason end,
                            const FormationTracker::InFormation& held = {});

/// A JSON number, or null for a non-finite value (min distances with one troop).
nlohmann::json number_or_null(double v);

}  // namespace shoal
