#pragma once
#include <cstdint>
#include <vector>

#include "method/claim.h"
#include "method/messages.h"
#include "method/troop_claim.h"

namespace shoal {

/// What a troop ranked below others in its cluster does (docs/method.md
/// "Plan"), each option with the claim it would publish.
enum class PlanOption : std::uint8_t {
  go_on = 0,        ///< its own way at its cruise speed
  bypass = 1,       ///< the two-troop answer (split, one lobe, follow) to the troop it meets
  slow_down = 2,    ///< its own way at a fraction of its cruise speed
  wait = 3,         ///< halt short of the higher troops' corridors, where it is clear
  cannot_wait = 4,  ///< nothing is clear, and where it stands is not either: it moves out
};
inline constexpr std::uint8_t kPlanOptionCount = 5;
const char* to_string(PlanOption o);

/// The troop as its leader plans it at tick k: its live robot centres, the
/// leader's way ahead (its own position first) and its cruise speed.
struct PlanInput {
  Tick k = 0;
  std::vector<Vec2> centres;
  std::vector<Vec2> way;
  double cruise = 0;
};

inline constexpr bool kPlannerBypasses = false;
/// The speed fractions the slow-down option tries, fastest first.
inline constexpr double kSlowDownFractions[] = {0.75, 0.5, 0.25};

/// What the troop does, the speed it goes at (< 0: its cruise speed; 0: it
/// halts) and the troop the option answers (0: none).
struct PlanChoice {
  PlanOption option = PlanOption::go_on;
  double speed_cap = -1;
  TroopId against = 0;
  bool operator==(const PlanChoice&) const = default;
};

/// Whether two claims conflict as promises that end at rest: some entries
/// meet in space and time, or where the two come to rest meet in space (a
/// claim's last entries hold from the end of its horizon on, as long as the
/// troop stands there).
bool claims_conflict_at_rest(const Claim& a, const Claim& b);

/// The region q's hull sweeps from where it stands to its target (inflated
/// as a claim is): where a troop below it must not come to rest.
Region remaining_corridor(const GroupInfo& q, const ClaimParams& p);

/// The claim of going round q along the way: the troop's centres spread to
/// both sides of its way by q's width, its own and the clearance (the room a
/// bypass's lobes may take), swept along the way at cruise. A troop that has
/// chosen to go round q publishes it until its lobes split.
Claim round_claim(const PlanInput& in, const GroupInfo& q, const ClaimParams& p);

/// The first troop of `others` (in their order) whose claim meets the troop
/// going on along its way at `speed`, or 0 when none does.
TroopId first_blocking(const PlanInput& in, double speed, const std::vector<const GroupInfo*>& others,
                       const ClaimParams& p);

/// The first troop of `above` whose claim meets the troop standing where it
/// is now (0: it may wait here; a higher troop whose way it stands on goes
/// round it, as round any standing troop).
TroopId blocks_waiting(const PlanInput& in, const std::vector<const GroupInfo*>& above,
                       const ClaimParams& p);

/// Whether the troop, at rest where claim c ends, stands in the remaining way
/// (remaining_corridor) of a higher troop that crosses or meets its own (not
/// one going the same way: that one comes up behind it). A troop ending at
/// its own target stands where it must: the others go round it.
bool rests_in_way(const Claim& c, const PlanInput& in, const GroupInfo& own,
                  const std::vector<const GroupInfo*>& above, const ClaimParams& p);

/// The plan of a troop (`own`: its GroupInfo of k - 1) ranked below `above`
/// (their samples of k - 1, rank 1 first), of the feasible options the one
/// that arrives first. Every option's claim ends at rest, and must neither
/// meet a higher troop's claim nor rest in a higher troop's way
/// (rests_in_way): go on; else the two-troop answer when the first troop it
/// meets comes at it or overtakes it and the room of its lobes (round_claim)
/// is clear; else the fastest slow-down; else wait where it stands. A troop
/// that stands in a higher troop's way already cannot wait there: it moves
/// on as fast as the higher claims let it, wherever it comes to rest
/// (`cannot_wait`); when none does, it waits where no claim meets it (the
/// higher troop goes round a troop standing in its way), else it goes on.
/// An option faster than `previous_speed` (m/s; < 0: none held back) is
/// new space: it must also be clear of `committed` (the claims the troops
/// below already hold), or the troop keeps to the slower ones.
PlanChoice plan_below(const PlanInput& in, const GroupInfo& own,
                      const std::vector<const GroupInfo*>& above,
                      const std::vector<const GroupInfo*>& committed, double previous_speed,
                      const ClaimParams& p);

}  // namespace shoal
