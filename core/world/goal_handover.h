#pragma once
#include <cstddef>
#include <vector>

#include "control/drive.h"
#include "geometry/pose.h"
#include "world/robot_state.h"

namespace shoal {

/// m, centre to centre: what a robot keeps from a wreck (a lost robot, which
/// stops for good where it is): a body each and room to pivot on one wheel
/// either way beside it.
double wreck_keep(const DriveLimits& d);

/// Which goal each robot of one troop drives to, given which of them are
/// lost (`lost`, and where each stands: `at`), as an index into `goals`, the
/// troop's goals in its robot order. A lost robot stands for good where it
/// stopped; one that stopped closer than `keep` to a live troop-mate's goal
/// would keep that mate from it for ever. Such a mate takes over a lost
/// robot's goal instead: of those no wreck of the troop blocks, the nearest
/// to its own goal (the lower index on a tie), each handed once. The others
/// keep their own. A pure function of the losses, so the World (which judges
/// arrival) and every robot's brain agree on it at every tick.
std::vector<std::size_t> handed_goals(const std::vector<Vec2>& goals, const std::vector<bool>& lost,
                                      const std::vector<Vec2>& at, double keep);
/// The same, with each robot's loss and position read from its state
/// (`troop`, in the troop's robot order, as the World and every brain hold it).
std::vector<std::size_t> handed_goals(const std::vector<Vec2>& goals,
                                      const std::vector<RobotState>& troop, double keep);

}  // namespace shoal
