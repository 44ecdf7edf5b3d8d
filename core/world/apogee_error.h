#pragma once
#include <optional>
#include <vector>

#include "method/messages.h"
#include "scenario/scenario.h"
#include "world/world.h"

namespace shoal {

/// A lobe's flock holds its frozen separation and world-frame bearing behind
/// its sub-leader (docs/method.md "Lorenz bypass"). Driven faster than
/// kLobeSpeedShare v_max (method/follower_room.h), the flock has less room to
/// close its errors; the report gives how far off it is where it matters, at
/// the apogee, where the lobe passes nearest the priority troop.

/// Every robot's pose at every tick, in World setup order.
using PoseTrails = std::vector<std::vector<Pose2>>;

/// m: the largest distance, over the robots `split` (the troop's LocalInfo as
/// it split) assigns to flock behind sub-leader `sp`, from a robot's control
/// point to where its frozen (l_d, psi_d) against `split.forward` puts it, at
/// the tick in [from, to] the sub-leader passes nearest its apogee, robots
/// lost by then left out. Nullopt for a sub-leader with no flock, no sample
/// in the window, or lost by its end (w's tallies say when).
std::optional<double> apogee_error(const Scenario& s, const World& w, const PoseTrails& trails,
                                   const LocalInfo& split, const SubLeaderPlan& sp, Tick from,
                                   Tick to);

}  // namespace shoal
