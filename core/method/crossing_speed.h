#pragma once
#include <vector>

#include "method/messages.h"
#include "scenario/scenario.h"

namespace shoal {

/// A troop that gave way at a crossing goes on behind the priority troop P
/// (it is released as the ways part, method/way_separation.h) and crosses P's
/// way faster than its cruise: at up to v_max as far as its followers keep
/// up, and at least kLobeSpeedShare v_max, as a troop that goes round P
/// drives its lobes (docs/method.md "Across P's way at bypass speed").
/// Yielding costs a troop the time P takes to clear its way, and then the
/// time it takes itself to clear P's: at a cruise speed of 0.05 m/s the
/// crossings of the 3 + 4 sweep cost 8.3-11.6 s, crossed at 0.8 v_max -2.0
/// to 2.2 s, at up to v_max -2.3 to 0.9 s. A troop that splits gets the
/// bypass speed for its whole manoeuvre; one that yields, only while it is in
/// P's way.

/// Of the ways that cross P's line, those within asin(kCrossingSine) (30
/// degrees) of it are followed, not crossed: a troop behind P on such a way
/// would only close up on it.
inline constexpr double kCrossingSine = 0.5;

/// The troop that asks, at tick k: its live robots' positions, its leader's
/// position and its target.
struct CrossingTroop {
  std::vector<Vec2> robots;
  Vec2 leader = Vec2::Zero();
  Vec2 target = Vec2::Zero();
};

/// Whether troop `n` is crossing the way of the moving troop `p` behind it:
/// n's way to its target crosses p's line (through p's centroid along its
/// heading) at kCrossingSine or more, n's leader is behind p's centroid along
/// p's heading and no further from p's corridor than n's hull is wide, and
/// one of n's robots is not yet beyond the corridor's far edge (p's hull
/// radius plus `clearance` plus kWaysMargin from the line).
bool crossing_behind(const CrossingTroop& n, const GroupInfo& p, double clearance);

/// The speed n's leader drives its route at, `route` (its cruise or
/// catch-up speed) or faster: kLobeSpeedShare v_max, or up to v_max as far as
/// its followers' `room` allows (roomy_speed; formation_room), while it is
/// crossing behind the troop `yielded_to` (one of `others`, the troop it last
/// yielded to and was released from: PairDecision::released_from), if
/// driving on to its target at that speed keeps every robot of it clearance
/// plus kWaysMargin from every hull robot of every other troop all the way
/// (predicted_separation); if that faster drive does not keep clear,
/// kLobeSpeedShare v_max if that does. A troop that went round P and reunited behind it,
/// or one that never gave way, keeps `route`: it stands in no one's way.
double crossing_speed(const Scenario& s, const CrossingTroop& n,
                      const std::vector<GroupInfo>& others, TroopId yielded_to, double route,
                      double room);

/// The troop of `troop` (its states at tick k, lost robots left out) led by
/// the robot at `leader`.
CrossingTroop crossing_troop(const std::vector<RobotState>& troop, const Vec2& leader,
                             const Vec2& target);

}  // namespace shoal
