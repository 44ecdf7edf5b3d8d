#pragma once
#include "control/drive.h"
#include "geometry/polyline.h"
#include "method/lorenz.h"

namespace shoal {

/// A lobe does not stand at its apogee while the priority troop P passes: it
/// turns onto a lane along f, P's line, as far out as the apogee, and drives
/// on at its cruise speed until the risk clears (docs/method.md "The lane").
/// The lane is parallel to P's corridor, so the clearance the apogee was
/// solved for holds all along it; a troop that kept moving loses only the
/// length its lobes add, not the time P takes to pass.

/// m: the longest lane. Past its end the lobe stands, as it did at the apogee.
inline constexpr double kMaxLane = 1.0;
/// m: a lane ends this far short of the troop's target along f, so that a
/// lobe never drives past where its troop is going.
inline constexpr double kLaneShortOfTarget = 0.3;
/// m: the radius of the turn from the lobe's end onto the lane (a curvature
/// of 20 1/m, within the followable 0.8 / b of the lobe itself).
inline constexpr double kLaneTurnRadius = 0.05;

/// m: a sub-leader this near its apogee (along its Lorenz path) is on its lane.
inline constexpr double kLaneReached = 0.005;

/// Of P's speed, the most a lobe drives along its lane when P comes up from
/// behind (the same-direction sector): P must still pass it.
inline constexpr double kLanePassShare = 0.5;

/// The lobe's speed on its lane: its cruise speed, or when P heads the same
/// way along the lane, no more than kLanePassShare of P's speed along it.
/// `p_velocity` is P's velocity (m/s), `forward` the unit lane direction.
double lane_speed(double cruise, const Vec2& p_velocity, const Vec2& forward);

/// Of v_max, the speed a leader's followers always keep up with: they hold
/// their slots (a lobe's flock translates with its sub-leader, the bearing
/// taken in the world frame) with that speed and some room to close their
/// errors. A leader drives faster only as far as its followers' demands leave
/// room (method/follower_room.h).
inline constexpr double kLobeSpeedShare = 0.8;
/// The speed a troop's plan asks its bypass to be driven at (its lobes and
/// lanes; the curvature ahead and the followers' room slow it,
/// lobe_speed_ceiling and flock_room): v_max. The bypass is the troop's answer to the priority
/// troop P, and the sooner it is driven the less it costs: a troop cruising at 0.05 m/s lost 6-13 s
/// on a frontal bypass driven at its cruise speed, and loses -4 to 9 s at 0.8 v_max (the lobe
/// arrives at its apogee early and drives on along its lane). Not when P comes up from behind (P's
/// velocity `p_velocity` along unit `forward`, the lane's direction, is positive: the
/// same-direction sector): there the troop must let P pass it, and it keeps
/// its cruise speed (lane_speed slows it further).
double bypass_speed(double cruise, const Vec2& p_velocity, const Vec2& forward,
                    const DriveLimits& d);

/// m: how far along its path a sub-leader looks for the curvature that
/// bounds its speed (about 1.5 s of driving at v_max).
inline constexpr double kLobeCurveLookahead = 0.2;

/// The fastest a sub-leader at arc length `s` of `path` can drive: V_m(kappa)
/// of the tightest curvature within kLobeCurveLookahead ahead (a robot on a
/// curve of curvature kappa at speed v drives its outer wheel at v (1 + b
/// kappa)). Not V_m of the whole lobe's tightest curvature: that is at its
/// ends only.
double lobe_speed_ceiling(const Polyline& path, double s, const DriveLimits& d);

/// s: how long a sub-leader takes to drive `path` at `cruise`, slowed where
/// lobe_speed_ceiling or kLobeSpeedShare v_max is lower (the speed its flock
/// always keeps up with: it may drive no faster): the time the split is
/// timed by.
double lobe_drive_time(const Polyline& path, double cruise, const DriveLimits& d);

/// How long the lane is from `spot` (the lobe's waiting spot) along unit
/// `forward` toward `target`: kMaxLane, or less so that it ends
/// kLaneShortOfTarget short of the target's station; 0 when that is behind.
double lane_length(const Vec2& spot, const Vec2& forward, const Vec2& target);

/// The sub-leader's whole way: its Lorenz path to `spot` (lobe_way), a turn
/// of radius kLaneTurnRadius onto `forward`, then straight along it so far
/// that the way runs `lane` m past the spot along `forward` in all.
Polyline bypass_way(const Bypass& b, const Vec2& spot, const Vec2& forward, double lane);

}  // namespace shoal
