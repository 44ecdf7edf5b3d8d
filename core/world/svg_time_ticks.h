#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "model/robot_state.h"
#include "world/svg_frame.h"

namespace shoal {

/// trajectories.svg puts a dot on every path at each multiple of this much
/// simulated time, so that the spacing of the dots shows a robot's speed and
/// dots of one time on different robots show how far apart they were then.
inline constexpr double kTimeTickSeconds = 5.0;
/// Every this many dots is larger and, on one robot per troop, labelled.
inline constexpr std::size_t kTimeTickMajorEvery = 4;

/// Ticks between two dots at a step of dt s: round(kTimeTickSeconds / dt), at least 1.
Tick time_tick_period(double dt);

/// The dots on a path of `poses` poses, pose k being the one at tick k: one at
/// each tick k * period with k >= 1 and k * period < poses.
std::size_t time_tick_count(std::size_t poses, double dt);

/// One robot's dots as a group of class `time-ticks`: a circle of class
/// `time-tick` per dot, filled with `colour`, titled with its time
/// ("t = 15 s"); every kTimeTickMajorEvery-th a bit larger, and with a text of
/// class `time-label` ("20 s") when `labelled`. Every robot's dots have the
/// same sizes, so those of one troop compare.
std::string svg_time_ticks(const SvgFrame& f, double dt, const std::vector<Vec2>& path,
                           const char* colour, RobotId robot, TroopId troop, bool labelled);

}  // namespace shoal
