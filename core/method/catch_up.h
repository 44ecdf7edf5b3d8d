#pragma once
#include <vector>

#include "method/messages.h"
#include "model/robot_state.h"
#include "scenario/scenario.h"

namespace shoal {

/// A troop that gave way (it went round a priority troop and reunited) is
/// late on its schedule. Back in formation on its route (`reaching`), its
/// leader may drive faster than its cruise speed to make the time up, when
/// the scenario allows it (`catch_up`, on unless the scenario or
/// `shoal run --no-catch-up` says false): docs/method.md "Catching up".

/// Of v_max, the fastest a catching-up leader drives: its followers hold
/// their slots with the formation law and need room to close their errors.
inline constexpr double kCatchUpShare = 0.8;

/// s: how late the troop's leader at `leader` is at tick `k`: the time now
/// less the time it would have taken to get as far along its straight route
/// (start to target) at cruise speed. Negative when ahead.
double lateness(const Scenario& s, const TroopSpec& t, const Vec2& leader, Tick k);

/// The speed the troop's leader drives its route at (m/s): its cruise speed,
/// or, catching up, the speed that would make up its lateness over the rest
/// of its route, at most kCatchUpShare v_max. Only back on its route after a
/// reunion (`plan.mode` reaching), with its way clear (way_clear_to_catch_up)
/// and while it answers no risk (`plan.risk`):
/// a troop that meets another gives way at its cruise speed, as the method
/// plans it. The troop's claim is planned at the same speed, so the troops
/// below it in a cluster keep clear of it.
double route_speed(const Scenario& s, const TroopSpec& t, const Vec2& leader, Tick k,
                   const LocalInfo& plan, bool way_clear);

/// m: another troop this near the rest of a troop's way (or ahead on it)
/// keeps it at its cruise speed: caught up at speed, a troop it gave way to
/// would be met again, and the pair decided anew.
inline constexpr double kCatchUpKeep = 1.0;

/// Whether the troop's way on, from its leader at `leader` to its target, is
/// clear enough to catch up: no other troop (of `others`, the other leaders'
/// GroupInfo) ahead of the leader along its route and within kCatchUpKeep
/// (plus its hull radius) of that way.
bool way_clear_to_catch_up(const std::vector<GroupInfo>& others, const TroopSpec& t,
                           const Vec2& leader);

/// route_speed with the way judged from the other leaders' GroupInfo, and
/// faster while the troop (its robots' states `troop`, led by the robot of
/// index `leader`) crosses behind the troop it was released from yielding
/// to, `yielded_to` (crossing_speed, method/crossing_speed.h, with its
/// followers' formation_room), in the same modes as catching up but whether
/// or not the scenario catches up: what the leader drives at and what its
/// claim is planned at, from one rule.
double route_speed(const Scenario& s, const TroopSpec& t, const std::vector<RobotState>& troop,
                   std::size_t leader, Tick k, const LocalInfo& plan,
                   const std::vector<GroupInfo>& others, TroopId yielded_to);

}  // namespace shoal
