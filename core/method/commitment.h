#pragma once
#include <cstdint>
#include <limits>
#include <vector>

#include "method/claim.h"
#include "method/messages.h"
#include "scenario/scenario.h"

namespace shoal {

/// Commitment (docs/method.md "Commitment"): what a troop has promised to
/// keep to, as opposed to its nominal claim, which says where it means to go.
/// Every tick each leader publishes an intent (where its robots may be if it
/// moves on) and its committed claim. An intent is committed one tick later,
/// by the same rule at every leader, when it meets no other troop's committed
/// claim and no intent committed ahead of it (commit order). Otherwise the
/// troop holds still for a tick and keeps its committed claim, which holds
/// every centre at rest. Two committed claims therefore never meet, and every
/// robot centre stays inside its own: robots of two troops never come closer
/// than twice the inflation.

/// A committed entry holds from its first tick until a newer commitment
/// replaces it: a committed claim always ends at rest.
inline constexpr Tick kForever = std::numeric_limits<Tick>::max();

/// How far a robot can get, and the margin about it.
struct ReachParams {
  double dt = 0.05;           ///< s per tick
  double v_max = 0.129;       ///< m/s: the fastest a centre moves
  double half_axle = 0.0265;  ///< b: the tightest turn a moving robot makes has radius b
  double inflate = 0.037;     ///< m: the body radius r about every centre
};
ReachParams reach_params(const Scenario& s);

/// The intents a troop tries, fastest first: v_max, v_max / 2, ...,
/// v_max / 2^(kIntentRungs - 1), then standing (0).
inline constexpr int kIntentRungs = 5;

/// The region that holds a robot's centre once it has driven at most
/// `reach` (m) from `pose`, inflated by p.inflate. A robot goes forward only
/// and turns no tighter than radius b (control/drive.h saturate), so within
/// R <= b pi / 2 it stays in the box [0, R] x [-b (1 - cos(R / b)), +...] of
/// its own frame; farther reaches take the disc of radius R.
Region reach_region(const Pose2& pose, double reach, const ReachParams& p);

/// A troop's claim on its live robots at `poses`, robot i driving at most
/// `reach[i]` (m), held from tick `from` on (kForever): one region per
/// robot, or, past kMaxClaimEntries robots, one per run of neighbours in
/// the list.
Claim reach_claim(const std::vector<Pose2>& poses, const std::vector<double>& reach, Tick from,
                  const ReachParams& p);

/// Whether every entry of `inner` lies in one entry of `outer`, in space
/// (every vertex inside) and in time.
bool claim_within(const Claim& inner, const Claim& outer);

/// The order intents are committed in, first first: a troop's rank in its
/// cluster, else its side of a two-troop decision (the priority troop first),
/// else after both; then the troop id. Any two leaders compute the same order
/// from the same samples, which is all the rule needs.
bool commits_before(const GroupInfo& a, const GroupInfo& b);

/// Whether the intent of `samples[which]` (the samples of one tick, one per
/// troop) is committed at the next tick: it meets no other troop's committed
/// claim and no intent committed before it in the commit order. Works out
/// only the troops ahead of it whose intents meet its own.
bool intent_committed(const std::vector<const GroupInfo*>& samples, std::size_t which);
/// The troop ids, sorted, of every sample whose intent is committed.
std::vector<TroopId> committed_intents(const std::vector<const GroupInfo*>& samples);

/// A troop at tick k, as its leader sees it: its live robots, the speed its
/// plan of k - 1 lets them drive at k (m/s; 0: they stand still), and which
/// have arrived (an arrived robot never moves again).
struct CommitInput {
  Tick k = 0;
  std::vector<Pose2> poses;
  double speed = 0.129;
  std::vector<bool> arrived;  ///< one per pose
  /// The fastest the intent asks for (m/s; < 0: v_max). A troop its plan
  /// halts asks for 0: standing, it claims no more than where it stands.
  double ask = -1;
};

/// The leader's commitment at tick k: the committed claim it publishes, the
/// speed every robot of the troop keeps to at k + 1 (0: it stands still;
/// `hold`: because its intent was refused), and its intent, which asks to
/// drive at `intent_speed` at k + 2.
struct Commitment {
  Claim commit;
  double speed = 0;
  bool hold = false;
  Claim intent;
  double intent_speed = 0;
};

/// One tick of the rule. `own`: the troop's GroupInfo of k - 1 (null when it
/// has none: at tick 0 the starting claim is taken on trust; later, a new
/// leader whose predecessor fell silent, which stands until it commits);
/// `others`: the other leaders' samples of k - 1. Committed: the intent of
/// k - 1 becomes the claim and the troop drives at k + 1 at the speed that
/// intent asked for. Not: it holds, and claims where its robots come to rest
/// when that lies within its claim of k - 1, else that claim again. Then the
/// new intent: the fastest rung whose reach meets none of the other troops'
/// committed claims of k - 1 (the rule at k + 1 decides).
Commitment commit_tick(const CommitInput& in, const GroupInfo* own,
                       const std::vector<GroupInfo>& others, const ReachParams& p);

}  // namespace shoal
