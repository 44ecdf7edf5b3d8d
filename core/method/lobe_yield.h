#pragma once
#include <vector>

#include "control/drive.h"
#include "method/lorenz.h"
#include "method/messages.h"
#include "method/troop_plan.h"

namespace shoal {

/// A lobe that waits at its apogee (or its lane's end) for the priority troop P must not stand in
/// P's way (docs/method.md "A lobe in the way moves on"). Its apogee was
/// placed clear of P's corridor as P went at the split; a wreck P goes round,
/// or a successor's new heading, can turn P's way into it since. Robots cannot
/// back away nor turn on the spot, and commitment never lets P touch the lobe,
/// so P and the lobe would stand so for good.

/// m: the farthest a waiting spot is pushed on past the apogee.
inline constexpr double kMaxLobePush = 0.5;

/// s: how far ahead P's way is looked at, at full speed. A lobe told to move
/// on drives at its troop's cruise speed, so it is out of P's way (some
/// 2 r + 2 cm sideways) well before P, slowed by commitment as it nears, gets
/// there.
inline constexpr double kLobeLookahead = 1.5;

/// Whether the robots of a lobe at `lobe` stand in P's way (its GroupInfo
/// `p`): some robot of P heads at one of them, passing closer than 2 r + 2 cm
/// within kLobeLookahead s of driving straight on at v_max.
bool lobe_holds_up(const GroupInfo& p, const std::vector<Pose2>& lobe, const DriveLimits& d);

/// Whether a lobe at `lobe`, on its lane or waiting, stands in the way of
/// P (its GroupInfo `p`) as P goes now, along its corridor `c`: some robot of
/// it passes closer than 2 r + 2 cm to the line of one of P's robots within
/// twice kLobeLookahead s of driving on at v_max. The lane was laid clear of
/// P's corridor as it was at the split; P's way can move into it since (a
/// successor's formation hangs off another robot, a wreck is gone round),
/// and the lobe must be out of it before P comes up, not only once a robot
/// of P heads at it (lobe_holds_up): within a few centimetres of each other
/// two troops can no longer commit a move (method/commitment.h).
bool lobe_in_corridor(const GroupInfo& p, const Corridor& c, const std::vector<Pose2>& lobe,
                      const DriveLimits& d);

/// The lobe's waiting spot pushed `step` m further on along its path's last
/// direction (at an apogee of the lobe, outward: away from P's corridor), at
/// most `max_push` m past the path's end. `spot` is the current waiting spot.
Vec2 pushed_on(const Bypass& b, const Vec2& spot, double step, double max_push);

/// The sub-leader's way to its waiting spot: the Lorenz path, then straight
/// on to `spot` when that lies past the path's end.
Polyline lobe_way(const Bypass& b, const Vec2& spot);

}  // namespace shoal
