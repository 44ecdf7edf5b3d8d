#pragma once
#include <cstdint>
#include <vector>

#include "method/claim.h"
#include "method/messages.h"
#include "method/troop_claim.h"

namespace shoal {

/// The speed fractions the slow-down option tries, fastest first.
inline constexpr double kSlowDownFractions[] = {0.75, 0.5, 0.25};

/// The troop as its leader plans it at tick k: its live robot centres, the
/// leader's way ahead (its own position first) and its cruise speed.
struct PlanInput {
  Tick k = 0;
  std::vector<Vec2> centres;
  std::vector<Vec2> way;
  double cruise = 0;
};

/// What the troop does, the speed cap it goes at (< 0: its cruise speed; 0:
/// it stands) and, when it cannot go on, the higher troop that holds it.
struct PlanChoice {
  PlanOption option = PlanOption::go_on;
  double speed_cap = -1;
  TroopId against = 0;
  bool operator==(const PlanChoice&) const = default;
};

/// Whether two claims conflict as promises that end at rest: some entries
/// meet in space and time, or where the two come to rest meet in space (a
/// claim's last entries hold on past its horizon, as long as the troop stands).
bool claims_conflict_at_rest(const Claim& a, const Claim& b);

/// Where q goes from where it stands, as regions inflated as a claim is: its
/// hull swept straight to its target, and the area its formation takes there
/// (turned however its goals are). A troop below it must not come to rest there.
std::vector<Region> remaining_way(const GroupInfo& q, const ClaimParams& p);

/// The claim of the troop going on along its way at `speed` from tick k.
Claim going_claim(const PlanInput& in, double speed, const ClaimParams& p);

/// Whether the troop, at rest where claim c ends, stands in the remaining way
/// (remaining_way) of a troop of `above` that crosses or meets its own
/// (not one going the same way: that one comes up behind it). A troop ending
/// at its own target stands where it must: the others go round it.
bool rests_in_way(const Claim& c, const PlanInput& in, const GroupInfo& own,
                  const std::vector<const GroupInfo*>& above, const ClaimParams& p);

/// The plan of a troop (`own`: its GroupInfo of k - 1) ranked below `above`
/// (their samples of k - 1, rank 1 first): the fastest option whose claim
/// meets no higher troop's claim (claims_conflict_at_rest) and does not come
/// to rest in a higher troop's way (rests_in_way): go on, else the fastest
/// slow-down, else wait where it stands, the safety fallback (a higher troop
/// whose way it stands on goes round it). An option faster than
/// `previous_speed` (m/s; < 0: the troop held nothing back) takes new space:
/// it must also be clear of the claims of `below` that move (the troops
/// ranked lower, already on their way there), or the troop keeps to a slower one.
PlanChoice plan_below(const PlanInput& in, const GroupInfo& own,
                      const std::vector<const GroupInfo*>& above,
                      const std::vector<const GroupInfo*>& below, double previous_speed,
                      const ClaimParams& p);

}  // namespace shoal
