#pragma once
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "method/troop_brain.h"

namespace shoal {

/// The tick-stamped inputs one robot has received, filed by tick, and the rule
/// that says when it holds exactly what it needs for tick k (docs/architecture.md
/// "One tick"). The agent process and the in-process runner both
/// use it, so both build the same Observation from the same samples.
class InputBook {
 public:
  explicit InputBook(const Scenario& s) : s_(s) {}

  void add(const RobotState& st) { states_[st.tick][st.id] = st; }
  void add(const LocalInfo& l) { local_[l.tick] = l; }
  void add(const GroupInfo& g) { add(std::make_shared<const GroupInfo>(g)); }
  /// Every book of a process (and, in-process, of the run) gets every
  /// leader's GroupInfo, claims and all: one copy, shared, rather than one each.
  void add(std::shared_ptr<const GroupInfo> g) { groups_[g->tick][g->troop] = std::move(g); }
  /// RunStatus(k): the robots lost so far, each with the tick it was declared
  /// lost, where each stands (a lost robot stops there: a wreck), and which
  /// were lost for silence (published_at: whose troop published nothing then).
  void set_status(Tick k, const std::map<RobotId, Tick>& lost_at,
                  const std::map<RobotId, Vec2>& wrecks = {}, const std::set<RobotId>& silent = {});
  /// RunStatus's word on the coordinator: none in the run, live, or lost from
  /// tick `lost_at` on (a leader waits for a live coordinator's answer).
  enum class Coordinator { none, live, lost };
  void set_coordinator(Coordinator c, Tick lost_at = 0);
  /// A coordinator's Arbitration answering the GroupInfo samples of `stamp`
  /// (one per cluster: a repeat replaces it), and its mark that it has
  /// published `answers` of them for that stamp. The two come on different
  /// topics, in any order: the stamp is answered once both are in.
  void add_arbitration(Tick stamp, const Arbitration& a) { arbitrations_[stamp][a.cluster] = a; }
  void add_coordinator_tick(Tick stamp, std::size_t answers) {
    coordinator_ticks_[stamp] = answers;
  }

  /// The oldest and newest ticks with any state filed.
  std::optional<Tick> oldest_state_tick() const;
  std::optional<Tick> newest_state_tick() const;

  /// The observation for tick k, or nullopt while something it needs is
  /// missing. strict (lockstep): exactly the samples of k and k - 1; otherwise
  /// (realtime) the newest ones not after k - 1, and no wait for RunStatus.
  std::optional<Observation> assemble(const TroopBrain& b, Tick k, bool strict) const;
  /// What b needs at tick k (TroopBrain::needs), or nullopt while a troop
  /// state of k is missing. Two robots of one troop with the same needs get
  /// the same Observation from assemble: it reads the brain for nothing else.
  std::optional<Needs> needs(const TroopBrain& b, Tick k) const;

  /// Drops what no tick after k can need (keeps k's LocalInfo and GroupInfo).
  void forget_through(Tick k);

 private:
  std::optional<std::vector<RobotState>> troop_states(const TroopBrain& b, Tick k) const;
  /// Troop t's GroupInfo of exactly k (exact), else its newest one not after k.
  const GroupInfo* group_sample(TroopId t, Tick k, bool exact) const;

  const Scenario& s_;
  std::map<Tick, std::map<RobotId, RobotState>> states_;
  std::map<Tick, LocalInfo> local_;
  std::map<Tick, std::map<TroopId, std::shared_ptr<const GroupInfo>>> groups_;
  std::optional<Tick> status_tick_;
  std::map<RobotId, Tick> lost_at_;
  std::map<RobotId, Vec2> wrecks_;
  std::set<RobotId> silent_;
  Coordinator coordinator_ = Coordinator::none;
  Tick coordinator_lost_at_ = 0;
  std::map<Tick, std::map<TroopId, Arbitration>> arbitrations_;  ///< by stamp, then cluster
  std::map<Tick, std::size_t> coordinator_ticks_;                ///< stamp -> answers written
};

}  // namespace shoal
