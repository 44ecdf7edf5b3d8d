#pragma once
#include <cstddef>
#include <vector>

#include "method/messages.h"
#include "model/robot_state.h"
#include "scenario/scenario.h"

namespace shoal {

/// A follower holds its slot (or its place in a lobe's flock) by a law that
/// adds to its leader's speed what closes its error: a leader that drives at
/// its robots' top speed leaves a lagging follower nothing to close it with.
/// The method's bypass drove every leader at kLobeSpeedShare v_max for that
/// room. A leader now drives faster, up to the top speed its drive and path
/// allow, as far as its followers' demands leave room: while every follower's
/// law asks no more than its wheels can give, the leader goes at its top
/// speed; when one asks more, the leader gives up that share of its speed
/// (docs/method.md "Driven as fast as the followers keep up").

/// The share (0-1] of its law's demand the most demanding follower could
/// drive (drive_share) if its leader drove at `top`: the followers of `troop`
/// in formation behind the robot of index `leader`, each at its slot
/// (slot_relative of `axles`, the troop's formation_axles), with the
/// formation law (sbc_law) on their states and the leader at `top` on its
/// present curvature. Asked at `top`, not at the leader's last speed: a
/// leader slowed by its followers' demands would find them met, speed up,
/// and be slowed again, tick by tick. Lost and arrived robots have no
/// demand; 1 when no follower is left.
double formation_room(const Scenario& s, const std::vector<Vec2>& axles,
                      const std::vector<RobotState>& troop, std::size_t leader, double top);

/// The same for a lobe's flock: the robots `plan` assigns to flock behind the
/// sub-leader `subleader` (its index in `t`'s robot order and in `troop`),
/// at their frozen separation and bearing against `plan.forward` (flock_law).
double flock_room(const Scenario& s, const TroopSpec& t, const std::vector<RobotState>& troop,
                  std::size_t subleader, const LocalInfo& plan, double top);

/// m/s: what a leader drives at whose drive allows `top`, with `room` (the
/// share its followers can drive, formation_room or flock_room): `top` scaled
/// by it, but never below `sure` (the speed its followers have always kept up
/// with) nor above `top`.
double roomy_speed(double sure, double top, double room);

}  // namespace shoal
