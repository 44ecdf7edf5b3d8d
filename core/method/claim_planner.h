#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "method/claim.h"
#include "method/messages.h"
#include "method/troop_claim.h"

namespace shoal {

/// The speed fractions the slow-down option tries, fastest first.
inline constexpr double kSlowDownFractions[] = {0.75, 0.5, 0.25};

/// The troop as its leader plans it at tick k: its live robot centres, the
/// leader's way ahead (its own position first), its cruise speed, and where
/// lost robots stand (wrecks, any troop's: they stop where they were lost).
struct PlanInput {
  Tick k = 0;
  std::vector<Vec2> centres;
  std::vector<Vec2> way;
  double cruise = 0;
  std::vector<Vec2> wrecks;
  double wreck_keep = 0;  ///< m, centre to centre, kept from a wreck (motion.h)
};

/// Whether every centre, shifted straight by d, keeps `keep` (centre to
/// centre) from every wreck, or, one closer already, gets no closer: a troop
/// beside its lost leader may leave it, never drive through it.
bool shift_clear_of_wrecks(const std::vector<Vec2>& centres, const Vec2& d,
                           const std::vector<Vec2>& wrecks, double keep);

/// What the troop does, the speed cap it goes at (< 0: its cruise speed; 0:
/// it stands), when it cannot go on the higher troop that holds it, and when
/// it makes way the spot its leader goes to (to stand there).
struct PlanChoice {
  PlanOption option = PlanOption::go_on;
  double speed_cap = -1;
  TroopId against = 0;
  Vec2 spot = Vec2::Zero();
  bool operator==(const PlanChoice&) const = default;
};

/// The shifts of the whole troop the make-way option tries, nearest first
/// (m); at each distance, directions from the troop's own way outward.
inline constexpr double kMakeWayDistances[] = {0.15, 0.3, 0.45, 0.6, 0.8, 1.0};
inline constexpr int kMakeWayDirections = 16;
/// The widest a make-way shift may turn off the troop's way to its target,
/// in steps of 2 pi / kMakeWayDirections.
inline constexpr int kMakeWayTurns = 3;
/// m: a leader this near its make-way spot has reached it; this near, with
/// the spot well off its nose, it stops there (it would circle the spot).
inline constexpr double kMakeWayReached = 0.03;
inline constexpr double kMakeWayNear = 0.10;
/// m: how much farther than standing where it is requires a make-way spot
/// keeps from every higher troop's way.
inline constexpr double kMakeWayMargin = 0.06;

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

/// Which part of a higher troop's remaining way a troop below keeps out of:
/// all of it, or only the area the troop takes at its target. A troop that
/// stands on another's way to its target is gone round (a detour); one that
/// stands where the other parks cannot be: that is the last place to leave.
enum class WayPart { whole, target };

/// Whether the troop, at rest where claim c ends, stands in the remaining way
/// (remaining_way, or its target part) of a troop of `above`: the whole of it
/// for one that crosses or meets its own way, the target part alone for one
/// going the same way (that one comes up behind it on its way, but parks where
/// it parks). A troop ending at its own target stands where it must: the
/// others go round it.
bool rests_in_way(const Claim& c, const PlanInput& in, const GroupInfo& own,
                  const std::vector<const GroupInfo*>& above, const ClaimParams& p,
                  WayPart part = WayPart::whole);

/// Where the troop may stand out of the way: the nearest shift of all its
/// centres (kMakeWayDistances x kMakeWayDirections) whose claim, going there
/// at cruise speed and standing, meets no claim of `above` or `others`
/// (claims_conflict_at_rest), comes to rest in no way of `above`
/// (rests_in_way, that part of them) and goes past no wreck closer than
/// in.wreck_keep (shift_clear_of_wrecks). Returns the spot of the troop's lead
/// (in.way's first point) shifted so; nullopt when no shift within reach is clear.
std::optional<Vec2> make_way_spot(const PlanInput& in, const GroupInfo& own,
                                  const std::vector<const GroupInfo*>& above,
                                  const std::vector<const GroupInfo*>& others, const ClaimParams& p,
                                  WayPart part = WayPart::whole);

/// The plan of a troop (`own`: its GroupInfo of k - 1) ranked below `above`
/// (their samples of k - 1, rank 1 first): the fastest option whose claim
/// meets no higher troop's claim (claims_conflict_at_rest) and does not come
/// to rest in a higher troop's way (rests_in_way): go on, else the fastest
/// slow-down. An option faster than `previous_speed` (m/s; < 0: the troop
/// held nothing back) takes new space: it must also be clear of the claims of
/// `below` that move (the troops ranked lower, already on their way there),
/// or the troop keeps to a slower one. Failing those it waits, and waits
/// only out of the higher troops' ways: where it stands when that is out of
/// them, else it makes way, to `kept_spot` (the spot it makes way to
/// already) while that stays clear, else to make_way_spot's (clear also of
/// `below` and `bystanders`, the troops outside the cluster). When no spot is
/// clear of the whole ways and the troop stands where a higher troop parks, it
/// makes way to a spot clear of their target areas alone (they go round it on
/// their way; where they park they cannot). Failing that it stands where it
/// is, the safety fallback (a higher troop whose way it stands on goes round it).
PlanChoice plan_below(const PlanInput& in, const GroupInfo& own,
                      const std::vector<const GroupInfo*>& above,
                      const std::vector<const GroupInfo*>& below, double previous_speed,
                      const ClaimParams& p, const std::vector<const GroupInfo*>& bystanders = {},
                      const std::optional<Vec2>& kept_spot = std::nullopt);

}  // namespace shoal
