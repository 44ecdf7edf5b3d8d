#pragma once
#include <vector>

#include "method/claim.h"
#include "method/messages.h"
#include "scenario/scenario.h"

namespace shoal {

/// How claims are drawn (docs/method.md "Claims"): over the risk horizon, in
/// slices, every robot centre inflated by half the clearance plus the drift.
struct ClaimParams {
  double dt = 0.05;         ///< s per tick
  Tick horizon = 200;       ///< ticks: T_h / dt
  std::size_t slices = 20;  ///< moving entries over the horizon, per moving part
  double body_radius = 0.037;
  double clearance = 0.124;  ///< c = 2 r + 0.05 m, centre to centre
  double drift = 0.02;       ///< e: how far a robot may stray from its plan (m)
  /// Ticks a part may fall behind its schedule (starting from rest, held up
  /// by local avoidance): each moving slice also holds the way back to where
  /// the part is `lag` ticks earlier, so a late part is still inside it.
  Tick lag = 40;
  /// The margin about every planned centre: c / 2 + e.
  double inflate() const { return clearance / 2 + drift; }
};
/// The one set of claim parameters every leader, the coordinator and the checker use.
ClaimParams claim_params(const Scenario& s);

/// A stopped troop's claim: one octagon about each robot centre, of radius
/// r + c / 2 + e, held for the whole horizon from tick k (so another troop may
/// still park among it). A troop too large for one entry per robot claims the
/// octagon about all its centres instead.
Claim stopped_claim(const std::vector<Vec2>& centres, Tick k, const ClaimParams& p);

/// A part of a troop that moves as one body: its robots' centres now, the way
/// its lead robot goes from here (polyline points in order; the lead's own
/// position first) and the speed it goes at. The part's centres keep their
/// offsets to the lead along the way, and stop at the way's end.
struct MovingPart {
  std::vector<Vec2> centres;
  std::vector<Vec2> way;
  double speed = 0;  ///< m/s
};

/// The claim of parts moving from tick k: per part, slices of the horizon,
/// each the octagon about the part's centres swept over its piece of the way
/// (inflated by c / 2 + e), then one entry at the end that holds it at rest.
/// Parts with no centres are skipped; a part with no way or no speed stands.
Claim moving_claim(const std::vector<MovingPart>& parts, Tick k, const ClaimParams& p);

/// Whether c is a standing troop's claim (stopped_claim's shape: every entry
/// holds from its first tick to the end of the horizon).
bool is_standing_claim(const Claim& c, const ClaimParams& p);

/// A troop's nominal claim (docs/method.md "Claims"): what it would claim going on at its
/// cruise speed straight from its leader to its target, from its GroupInfo
/// alone (the hull holds every centre), so that every leader and the
/// coordinator compute it alike. An arrived troop's is its hull at rest.
Claim nominal_claim(const GroupInfo& g, const ClaimParams& p);
/// A box that holds every region of nominal_claim(g, p) with a millimetre
/// to spare, from the hull and the straight way alone: the claim's 21
/// octagons need not be drawn for a troop far from every other. Unbounded
/// when the claim could leave the way (a negative or non-finite speed).
ClaimBox nominal_claim_reach(const GroupInfo& g, const ClaimParams& p);

/// The claim a leader publishes at tick k for its troop as it moves now:
/// at rest (stopped_claim) when it has arrived or is halted (a speed cap of
/// 0); split, a part per lobe along its sub-leader's Lorenz path at the
/// synchronised speed; otherwise the whole troop along `route_ahead` (the
/// leader's way to its goal, its own position first) at `route_speed` (the
/// speed its leader drives its route at: method/catch_up.h) or its cap. Lost
/// robots are obstacles, not part of the claim. `goals`: the troop's goals
/// given the losses (goals_given_losses), in its robot order.
Claim troop_claim(const Scenario& s, const TroopSpec& t, const std::vector<RobotState>& troop,
                  const std::vector<Pose2>& goals, const LocalInfo& plan,
                  const std::vector<Vec2>& route_ahead, Tick k, double route_speed);

}  // namespace shoal
