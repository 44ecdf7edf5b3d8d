#pragma once
#include <string>

#include "scenario/scenario.h"
#include "world/world.h"

namespace shoal {

/// trajectories.svg: every robot's path (from the recording's poses), coloured
/// by troop, its start (circle) and goal (cross), lost robots marked.
/// `poses[i]` is the sequence of robot i's positions, in World setup order.
std::string trajectory_svg(const Scenario& s, const World& w,
                           const std::vector<std::vector<Vec2>>& poses);

}  // namespace shoal
