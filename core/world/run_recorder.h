#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "method/arbitration.h"
#include "method/messages.h"
#include "world/apogee_error.h"
#include "world/claim_check.h"
#include "world/formation_tracker.h"
#include "world/recording.h"
#include "world/report.h"
#include "world/trajectory_svg.h"
#include "world/world.h"

namespace shoal {

/// Everything a run keeps while it steps — the per-tick recording, the
/// formation error, each robot's trail, each troop's phase timeline — and the
/// run folder it writes at the end. The simulator and the in-process runner
/// both use it, so both write the same report for the same run.
///
/// The leaders' samples come in any order (a simulator hears them on its own
/// readers, beside the commands it steps on); what the report makes of them
/// must not depend on that. So the LocalInfo of tick j is filed and taken in
/// only when the state of tick j + 1 + kLag is recorded, troop by troop; a
/// simulator in lockstep holds every live troop's samples of j by then
/// (holds()), and the in-process runner trivially does.
class RunRecorder {
 public:
  /// Ticks a leader's samples may trail the commands of their tick.
  static constexpr Tick kLag = 4;

  explicit RunRecorder(const Scenario& s);

  /// Call at tick 0 and after every step.
  void record(const World& w);
  /// A troop's LocalInfo, for its phase timeline (any order).
  void observe(const LocalInfo& l);
  /// A leader's GroupInfo, for the claim checks (any order).
  void observe(const GroupInfo& g);
  /// An arbitration in force for the samples of `stamp`, decided by `by`
  /// ("coordinator" or "fallback"): the report keeps each decision once per
  /// membership, at the first stamp it was in force (any order).
  void observe(const Arbitration& a, Tick stamp, const std::string& by);
  /// Whether the LocalInfo and GroupInfo of tick j are in from each of `troops`.
  bool holds(Tick j, const std::vector<TroopId>& troops) const;
  /// Takes in every LocalInfo filed: the run is over (call before report()).
  void flush();
  /// LocalInfo samples that came after their tick was taken in (left out).
  std::uint64_t late() const { return late_; }
  /// The simulator declared the coordinator lost at tick k (the leaders'
  /// fallback decides from then on).
  void coordinator_lost(Tick k) { coordinator_lost_ = k; }

  /// The deterministic report (build_report plus phases): everything but
  /// `wall_clock` and `meta`, which the caller adds.
  nlohmann::json report(const World& w, const std::string& scenario_hash, const std::string& mode,
                        EndReason end) const;

  /// Writes report.json, recording.csv, claims.csv and trajectories.svg into dir.
  void write(const std::string& dir, const World& w, const nlohmann::json& report) const;

  const Recording& recording() const { return recording_; }
  /// Each robot's position at every tick, in World setup order.
  const std::vector<std::vector<Vec2>>& trails() const { return trail_; }
  /// The phase markers of the picture: each split, each sub-leader's apogee, each reunion.
  std::vector<SvgMark> marks(const World& w) const;

 private:
  Vec2 troop_centroid(const World& w, TroopId t, Tick k) const;
  /// Takes in the LocalInfo filed for ticks up to `through`, in tick order.
  void take_in(Tick through);
  void take(const LocalInfo& l);
  const Scenario& s_;
  Recording recording_;
  /// Judging the ticks still waiting changes no figure already given: report() may finish it.
  mutable ClaimCheck claims_;
  FormationTracker formation_;
  std::vector<std::vector<Vec2>> trail_;
  PoseTrails poses_;  ///< trail_ with headings: the flocks' control points
  std::map<Tick, std::map<TroopId, LocalInfo>> filed_;  ///< LocalInfo not taken in yet
  std::optional<Tick> taken_through_;
  std::uint64_t late_ = 0;
  std::map<TroopId, std::vector<std::pair<TroopMode, Tick>>> phases_;
  /// Ticks each troop was held still: its intent was not committed.
  std::map<TroopId, std::uint64_t> held_;
  std::map<TroopId, Tick> newest_local_;
  std::map<TroopId, LocalInfo> last_local_;
  std::map<TroopId, std::vector<std::pair<Maneuver, Tick>>> maneuvers_;
  /// More than two troops: each leader's (rank, option, against) by tick.
  std::map<TroopId, std::map<Tick, std::tuple<std::uint32_t, PlanOption, TroopId>>> plans_;
  std::map<TroopId, nlohmann::json> decisions_;       ///< arrays of decisions, in order
  std::map<TroopId, nlohmann::json> bypasses_;        ///< arrays of splits, in order
  std::map<TroopId, std::vector<LocalInfo>> splits_;  ///< the LocalInfo of each, in order
  /// bypasses_ of troop `id`, each sub-leader with its apogee_error.
  nlohmann::json bypasses_of(const World& w, TroopId id) const;
  /// Each decision by (cluster, epoch, who decided, active, members): its
  /// first stamp, and the record made of it then.
  std::map<std::tuple<std::uint32_t, std::uint64_t, std::string>, std::pair<Tick, nlohmann::json>>
      arbitrations_;
  std::optional<Tick> coordinator_lost_;
  /// Per troop, the tick intervals [from, to] its leader believed it had
  /// priority (LocalInfo: a risk in force and priority), for the check that no
  /// cluster ever has two troops moving as priority.
  std::map<TroopId, std::vector<std::pair<Tick, Tick>>> priority_beliefs_;
};

}  // namespace shoal
