#pragma once
// --tracking-delay ROBOT=TICKS, read the same by shoal-sim, which applies it,
// and by `shoal run`, which refuses a bad one before it starts any process.
#include <map>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace shoal::run {

/// Ticks a camera report may be late at most: 3 s at the default dt.
inline constexpr unsigned kMaxTrackingDelay = 60;

/// Each value ROBOT=TICKS, ROBOT a robot id of `s` (when given) and TICKS an
/// integer in [0, kMaxTrackingDelay]. Throws std::invalid_argument
/// ("--tracking-delay VALUE: what was wrong; what was expected").
std::map<RobotId, unsigned> parse_tracking_delays(const std::vector<std::string>& values,
                                                  const Scenario* s);

}  // namespace shoal::run
