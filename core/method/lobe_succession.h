#pragma once
#include <vector>

#include "method/messages.h"
#include "method/troop_plan.h"
#include "scenario/scenario.h"

namespace shoal {

/// Losses in a crossing (docs/method.md "Losses in a crossing"): a lobe goes
/// on round the priority troop P when its sub-leader is lost, and it is placed
/// against P's way, not against where a successor of P's leader happens to
/// head.

/// P's corridor as a bypass is planned against it. A troop led by its first
/// robot, or arrived: corridor_of. One led by a successor runs along its way, from its
/// centroid to its target: the successor sets off round its predecessor's
/// wreck, and its heading then swings far off the way the troop goes on.
Corridor corridor_against(const Scenario& s, const GroupInfo& p);

/// The split troop's plan `p` with every lobe whose sub-leader is lost in
/// `troop` handed to the robot of the lobe (those that flock behind it)
/// front-most along the plan's forward direction (lower id on a tie). Its
/// path and waiting spot are the lost sub-leader's, moved by where it stands
/// from the wreck: the lobe keeps its shape, so it keeps the clearance its
/// path was solved for. The others flock behind it at the offsets they hold
/// now. A lobe with no live robot is dropped. Returns whether anything was
/// handed over.
bool hand_over_lost_subleaders(LocalInfo& p, const std::vector<RobotState>& troop,
                               const Scenario& s);

}  // namespace shoal
