#pragma once
#include <vector>

#include "control/drive.h"
#include "geometry/pose.h"
#include "model/robot_state.h"

namespace shoal {

/// m, centre to centre: what a robot keeps from a wreck (a lost robot, which
/// stops for good where it is): a body each and room to pivot on one wheel
/// either way beside it.
double wreck_keep(const DriveLimits& d);

/// m, centre to centre: how far apart two goals a wreck displaced (below) stay
/// from each other and from the troop's other goals: two bodies and 2 cm.
double goal_apart(const DriveLimits& d);

/// The goal each robot of one troop drives to, given the run's wrecks. A
/// wreck closer than `keep` to a live robot's goal would keep it from it for
/// ever: formation slots and the robots' wreck routing keep `keep` from every
/// wreck, and in a crossing one troop's start is often another's target.
/// - Such a robot first takes a lost troop-mate's goal that no wreck blocks:
///   the nearest to its own (the lower index on a tie), each handed once,
///   blocked robots in robot order.
/// - A goal still blocked (no such goal left) moves off the wrecks: to the
///   nearest point at `keep` + 1 cm from every wreck and `apart` from the
///   troop's other live goals, its heading kept. Without such a point in
///   reach (a goal walled in by wrecks) it stays as it is.
/// `own`: the troop's goals in its robot order; `lost`: which of them are
/// lost; `wrecks`: where every lost robot of the run stands, any troop's.
/// Without a wreck near a goal nothing changes. A pure function, so the World
/// (which judges arrival) and every robot's brain agree on it at every tick.
std::vector<Pose2> goals_given_wrecks(const std::vector<Pose2>& own, const std::vector<bool>& lost,
                                      const std::vector<Vec2>& wrecks, double keep, double apart);
/// The same, with the troop's losses read from its states (`troop`, in its
/// robot order) and the room from the robots' drive.
std::vector<Pose2> goals_given_wrecks(const std::vector<Pose2>& own,
                                      const std::vector<RobotState>& troop,
                                      const std::vector<Vec2>& wrecks, const DriveLimits& d);

}  // namespace shoal
