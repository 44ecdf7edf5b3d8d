#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "method/messages.h"

namespace shoal {

/// Checks, tick by tick, the two promises of the committed claims
/// (method/commitment.h), from each troop's committed claim published with
/// GroupInfo(k) and the robots' centres at k + 1 (the first tick the claim is
/// answerable for):
/// - every robot centre of the troop lies inside its troop's committed claim;
/// - no two troops' committed claims of the same tick intersect in space and time.
/// It also keeps, for claims.csv, the entries of each committed claim that
/// hold k + 1, which is all an after-the-fact check of both promises needs.
/// The nominal claims (where each troop means to go, over the horizon) make
/// no promise; how well they foretold the troop is measured: how often two of
/// one tick meet (`nominal_conflicts`), and, on the claims of every tenth
/// tick, how far the centres over the next horizon strayed out of them
/// (`horizon_outside`).
/// Samples may come in any order (a simulator hears GroupInfo on its own
/// reader); a tick is judged once its positions are known and the newer
/// ticks show every claim of it has had time to arrive, or at the end.
class ClaimCheck {
 public:
  /// `horizon`: ticks a claim answers for (ClaimParams::horizon); `settle`:
  /// a tick is judged once positions this many ticks newer are in.
  explicit ClaimCheck(Tick horizon = 200, Tick settle = 20) : horizon_(horizon), settle_(settle) {}
  /// A leader's GroupInfo (its claims) of tick g.tick.
  void observe(const GroupInfo& g);
  /// Whether troop t's claim of tick k is in (or k is judged already).
  bool holds(Tick k, TroopId t) const;
  /// The robots' states at tick k (after a step, or at tick 0).
  void record(Tick k, const std::vector<RobotState>& states);
  /// Keeps troop t's whole nominal claim of tick k for the picture (a decision tick),
  /// when it has not been judged yet.
  void keep(TroopId t, Tick k) { keep_.insert({t, k}); }
  /// The claims kept, in the order they were judged.
  const std::vector<std::tuple<TroopId, Tick, Claim>>& kept() const { return kept_; }
  /// Ends the run: the claims of its last `settle` ticks are not judged (a
  /// simulator cannot know whether every one of them has reached it yet, and
  /// the report must not depend on that).
  void finish();

  std::uint64_t outside() const { return outside_; }   ///< robot-ticks out of their claim
  double max_outside() const { return max_outside_; }  ///< m, the farthest a centre strayed
  /// Troop-pair ticks of intersecting committed claims.
  std::uint64_t conflicts() const { return conflicts_; }
  /// Troop-pair ticks of intersecting nominal claims (no promise broken).
  std::uint64_t nominal_conflicts() const { return nominal_conflicts_; }
  std::uint64_t judged() const { return judged_; }  ///< troop claims judged
  /// Robot-ticks out of a claim made up to `horizon` ticks before, and how far (m).
  std::uint64_t horizon_outside() const { return horizon_outside_; }
  double horizon_max_outside() const { return horizon_max_outside_; }
  /// The report's `claims` section.
  nlohmann::json summary() const;
  /// claims.csv's lines: tick,troop,from,to,then the region's vertices x,y,
  /// counter-clockwise (formatted when asked: a sweep never asks).
  std::string text() const;
  std::size_t lines() const { return held_.size(); }
  static const char* header();

 private:
  struct Claims {
    Claim nominal, commit;
  };
  void judge(Tick k);
  /// How many pairs of the troops' claims (`which` of them) meet.
  static std::uint64_t pairs_in_conflict(const std::map<TroopId, Claims>& claims,
                                         Claim Claims::*which);
  using Centres = std::map<TroopId, std::vector<Vec2>>;  ///< live robots' centres by troop
  /// Holds each claim followed over its horizon against the centres at p.
  void follow(Tick p, const Centres& at);
  void hold(const std::map<TroopId, Claim>& claims, Tick p, const Centres& at);
  std::map<Tick, std::map<TroopId, Claims>> waiting_;   ///< claims by the tick they were published
  std::map<Tick, Centres> centres_;                     ///< for the ticks still to judge
  std::map<Tick, std::map<TroopId, Claim>> following_;  ///< judged claims, over their horizon
  Tick horizon_;
  Tick settle_;
  std::uint64_t horizon_outside_ = 0;
  double horizon_max_outside_ = 0;
  Tick newest_position_ = 0;
  Tick judged_through_ = 0;
  bool judged_any_ = false;
  std::uint64_t outside_ = 0, conflicts_ = 0, nominal_conflicts_ = 0, judged_ = 0, late_ = 0;
  double max_outside_ = 0;
  struct Held {  ///< an entry that holds `tick`, for claims.csv
    Tick tick = 0;
    TroopId troop = 0;
    ClaimEntry entry;
  };
  std::vector<Held> held_;
  std::set<std::pair<TroopId, Tick>> keep_;
  std::vector<std::tuple<TroopId, Tick, Claim>> kept_;
};

}  // namespace shoal
