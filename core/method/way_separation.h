#pragma once
#include "method/messages.h"

namespace shoal {

/// Two troops' ways in space and time (docs/method.md "Released as the
/// ways part"): each troop's hull carried rigidly along a straight line at a
/// constant speed. The troop that gives way, N, drives toward its target at
/// its cruise speed from now on; the priority troop P drives on along its
/// heading at its speed, at least its cruise speed (a P held for a tick is
/// coming on), each until it reaches its target, where it stands.
///
/// A troop that yields waits, and one that follows keeps behind P, until P
/// has passed, or until the risk circles part. Both are later than needed:
/// N can go as soon as driving on keeps it clear of P all the way, which
/// for a troop behind P whose route leaves P's at 15 degrees is metres
/// before the circles part, and for one that yields at a crossing is as
/// soon as it reaches P's line behind P's last robot rather than when that
/// robot has passed its front.

/// s: the furthest ahead the ways are looked at.
inline constexpr double kWaysHorizon = 60.0;

/// The smallest centre distance between a hull robot of n and one of p over
/// the next `horizon` s, as above (m).
double predicted_separation(const GroupInfo& n, const GroupInfo& p, double horizon);

/// m beyond the clearance the ways must keep: a formation is no rigid hull
/// (its followers lag and swing as the leader speeds up and turns), and a
/// robot that nears another troop turns away from it.
inline constexpr double kWaysMargin = 0.05;

/// Whether n, driving on to its target at its cruise speed, keeps every hull
/// robot at least `clearance` + kWaysMargin from every one of p's all the way
/// there (and within kWaysHorizon). Never for troops whose targets lie within
/// both hulls' radii and that distance of each other: the one arriving
/// second parks among the other (troop_plan.h parks_among), a robot at a
/// time, and no rigid hull says where it goes.
bool ways_part(const GroupInfo& n, const GroupInfo& p, double clearance);

}  // namespace shoal
