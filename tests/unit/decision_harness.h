#pragma once
// The harness of the two-leader decision tests (docs/method.md "Priority"):
// real TroopBrains stepping a World in-process, one brain per robot, the
// leader's LocalInfo of tick k handed to its troop for k + 1, and each
// leader's GroupInfo of tick k handed to the other leaders for k + 1 unless a
// configurable delay holds it back. A leader that lacks its peer's sample for
// k - 1 is stepped without it (Observation::groups_prev misses that peer) and
// must hold. check_two_leader_run holds the invariants every tick must keep:
// never two priority troops, never two splits, the priority troop unchanged,
// the decision latched until the risk clears.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "method/troop_brain.h"
#include "scenario/scenario_loader.h"
#include "shipped_scenario.h"
#include "world/world.h"

namespace shoal::test {

/// Extra delay (ticks) of the GroupInfo stamped `stamp` from troop `from` to troop `to`.
using DelayFn = std::function<Tick(TroopId from, TroopId to, Tick stamp)>;
/// Rewrites a GroupInfo as troop `to` receives it (to make f change under a decision).
using TamperFn = std::function<void(GroupInfo& g, TroopId to)>;

/// World + one TroopBrain per robot, stepped in lockstep without comm.
class Harness {
 public:
  explicit Harness(const Scenario& s) : s_(s), world_(World::from_scenario(s)) {
    for (const auto& setup : world_.setups()) brains_.emplace_back(s_, setup.id);
  }

  bool reverse = false;  ///< step the robots in reverse order within a tick
  /// Realtime-like delivery (InputBook::assemble with strict = false): when the
  /// sample for k - 1 has not arrived, hand over the newest one that has.
  bool stale = false;
  DelayFn delay;  ///< none: every sample arrives for the next tick
  TamperFn tamper;

  const World& world() const { return world_; }
  /// The LocalInfo each leader published at tick k, by troop.
  const std::vector<std::map<TroopId, LocalInfo>>& locals() const { return locals_; }
  /// The GroupInfo each leader published at tick k, by troop.
  const std::vector<std::map<TroopId, GroupInfo>>& groups() const { return groups_; }
  /// The GroupInfo each leader was handed at tick k (stamped k - 1, older when stale), by troop.
  const std::vector<std::map<TroopId, std::vector<GroupInfo>>>& received() const {
    return received_;
  }
  /// Whether the leader of a troop had every peer's sample for k - 1 at tick k.
  bool had_peers(Tick k, TroopId t) const { return had_peers_.at(k).at(t); }

  void tick() {
    const Tick k = world_.tick();
    const std::vector<RobotState> states = world_.states();
    std::map<TroopId, LocalInfo> locals;
    std::map<TroopId, GroupInfo> groups;
    std::map<TroopId, std::vector<GroupInfo>> received;
    std::map<TroopId, bool> had;
    const std::size_t n = brains_.size();
    for (std::size_t step = 0; step < n; ++step) {
      const std::size_t i = reverse ? n - 1 - step : step;
      TroopBrain& b = brains_[i];
      if (states[i].lost) continue;
      Observation obs;
      obs.tick = k;
      for (RobotId id : b.troop_robots()) obs.troop.push_back(states[world_.index_of(id)]);
      const Needs needs = b.needs(k, obs.troop);
      if (needs.local_prev) obs.local_prev = local_prev_.at(b.troop());
      if (needs.leads) had[b.troop()] = true;
      if (needs.groups_prev)
        for (const auto& t : s_.troops) {
          if (t.id == b.troop()) continue;
          const auto& arrival = arrival_.at({t.id, b.troop()});
          const auto it = arrival.find(k - 1);
          std::optional<Tick> stamp;
          if (it != arrival.end() && it->second <= k) {
            stamp = k - 1;
          } else if (stale) {
            for (Tick j = k - 1; j-- > 0;)
              if (arrival.at(j) <= k) {
                stamp = j;
                break;
              }
          }
          if (!stamp || *stamp != k - 1) had[b.troop()] = false;
          if (!stamp) continue;  // not arrived yet: step without it
          GroupInfo g = sent_.at(t.id).at(*stamp);
          if (tamper) tamper(g, b.troop());
          obs.groups_prev.push_back(g);
        }
      if (needs.leads) received[b.troop()] = obs.groups_prev;
      const Decision d = b.step(obs);
      world_.set_command(i, d.command);
      if (d.local) locals[b.troop()] = *d.local;
      if (d.group) groups[b.troop()] = *d.group;
    }
    // Samples are delivered in order: a late one holds back those behind it.
    for (const auto& [from, g] : groups) {
      sent_[from][k] = g;
      for (const auto& t : s_.troops) {
        if (t.id == from) continue;
        Tick& last = last_arrival_[{from, t.id}];
        last = std::max(last, k + 1 + (delay ? delay(from, t.id, k) : 0));
        arrival_[{from, t.id}][k] = last;
      }
    }
    local_prev_ = locals;
    locals_.push_back(locals);
    groups_.push_back(groups);
    received_.push_back(received);
    had_peers_.push_back(had);
    world_.step();
  }

  void run() {
    const Tick limit = static_cast<Tick>(s_.time_limit / s_.dt);
    while (!world_.all_settled() && world_.tick() < limit) tick();
  }

 private:
  const Scenario& s_;
  World world_;
  std::vector<TroopBrain> brains_;
  std::map<TroopId, LocalInfo> local_prev_;
  std::map<TroopId, std::map<Tick, GroupInfo>> sent_;
  std::map<std::pair<TroopId, TroopId>, std::map<Tick, Tick>> arrival_;
  std::map<std::pair<TroopId, TroopId>, Tick> last_arrival_;
  std::vector<std::map<TroopId, LocalInfo>> locals_;
  std::vector<std::map<TroopId, GroupInfo>> groups_;
  std::vector<std::map<TroopId, std::vector<GroupInfo>>> received_;
  std::vector<std::map<TroopId, bool>> had_peers_;
};

/// The priority troop a leader obeys, or 0 when it has no decision.
inline TroopId obeyed_priority(const LocalInfo& l) {
  if (!l.risk) return 0;
  return l.priority ? l.troop : l.peer;
}

inline bool same_plan(const LocalInfo& a, const LocalInfo& b) {
  if (a.mode != b.mode || a.risk != b.risk || a.priority != b.priority ||
      a.maneuver != b.maneuver || a.epoch != b.epoch || a.peer != b.peer ||
      a.split_tick != b.split_tick || a.subleaders.size() != b.subleaders.size() ||
      a.assignments.size() != b.assignments.size())
    return false;
  for (std::size_t i = 0; i < a.subleaders.size(); ++i)
    if (a.subleaders[i].robot != b.subleaders[i].robot) return false;
  for (std::size_t i = 0; i < a.assignments.size(); ++i)
    if (a.assignments[i].robot != b.assignments[i].robot ||
        a.assignments[i].role != b.assignments[i].role)
      return false;
  return true;
}

/// The priority invariants (docs/method.md "Priority") at every tick of a two-troop run.
/// `priority` is the troop that must get priority.
inline void check_two_leader_run(const Harness& h, TroopId priority, TroopId other) {
  const auto& locals = h.locals();
  std::optional<LocalInfo> prev[2];
  for (Tick k = 0; k < locals.size(); ++k) {
    SCOPED_TRACE("tick " + std::to_string(k));
    ASSERT_TRUE(locals[k].count(priority) && locals[k].count(other));
    const LocalInfo& p = locals[k].at(priority);
    const LocalInfo& n = locals[k].at(other);
    // Never two priority troops, never two splits.
    ASSERT_FALSE(p.risk && p.priority && n.risk && n.priority) << "both believe priority";
    ASSERT_FALSE(p.mode == TroopMode::bifurcation && n.mode == TroopMode::bifurcation)
        << "both split";
    // Every decision is the same one: the expected priority troop, one epoch.
    for (const LocalInfo* l : {&p, &n}) {
      if (!l->risk) continue;
      EXPECT_EQ(obeyed_priority(*l), priority) << "troop " << l->troop;
      if (l->priority) {
        // The priority troop never changes its behaviour.
        EXPECT_TRUE(l->mode == TroopMode::maintenance || l->mode == TroopMode::arrived);
        EXPECT_TRUE(l->assignments.empty());
        EXPECT_TRUE(l->subleaders.empty());
        EXPECT_EQ(l->maneuver, Maneuver::none);
      }
    }
    if (p.risk && n.risk) {
      EXPECT_EQ(p.epoch, n.epoch);
      EXPECT_EQ(p.peer, other);
      EXPECT_EQ(n.peer, priority);
    }
    // The priority troop never leaves maintenance, never gets assignments, and
    // its leader drives its route unchanged.
    EXPECT_TRUE(p.mode == TroopMode::maintenance || p.mode == TroopMode::arrived)
        << to_string(p.mode);
    EXPECT_TRUE(p.assignments.empty());
    EXPECT_LT(p.speed_cap, 0);
    EXPECT_EQ(p.route_shift, 0);
    // Latched: while the risk lasts, epoch, priority and the scores of the
    // decision stay; a leader that missed its peer's sample holds its plan.
    const LocalInfo* now[2] = {&p, &n};
    const TroopId ids[2] = {priority, other};
    for (int j = 0; j < 2; ++j) {
      if (prev[j] && prev[j]->risk && now[j]->risk) {
        EXPECT_EQ(now[j]->epoch, prev[j]->epoch) << "troop " << ids[j];
        EXPECT_EQ(now[j]->priority, prev[j]->priority) << "troop " << ids[j];
        EXPECT_EQ(now[j]->f_self, prev[j]->f_self) << "troop " << ids[j];
        EXPECT_EQ(now[j]->f_peer, prev[j]->f_peer) << "troop " << ids[j];
      }
      const bool arriving =
          now[j]->mode == TroopMode::arrived && prev[j] && prev[j]->mode != TroopMode::arrived;
      if (prev[j] && !h.had_peers(k, ids[j]) && prev[j]->mode != TroopMode::unification &&
          !arriving) {
        EXPECT_TRUE(same_plan(*now[j], *prev[j])) << "troop " << ids[j] << " did not hold";
      }
      prev[j] = *now[j];
    }
    // The decision echoed in GroupInfo is the one obeyed.
    for (TroopId t : {priority, other}) {
      const GroupInfo& g = h.groups()[k].at(t);
      const LocalInfo& l = locals[k].at(t);
      EXPECT_EQ(g.decision_epoch, l.risk ? l.epoch : 0);
      EXPECT_EQ(g.decision_priority, obeyed_priority(l));
      EXPECT_EQ(g.decision_peer, l.risk ? l.peer : 0);
    }
  }
}

/// First tick at which a troop's leader had a decision, if any.
inline std::optional<Tick> first_risk(const Harness& h, TroopId t) {
  for (Tick k = 0; k < h.locals().size(); ++k)
    if (h.locals()[k].at(t).risk) return k;
  return std::nullopt;
}

inline bool saw_mode(const Harness& h, TroopId t, TroopMode m) {
  for (const auto& l : h.locals())
    if (l.at(t).mode == m) return true;
  return false;
}

inline void expect_everyone_home(const Harness& h) {
  const World& w = h.world();
  EXPECT_TRUE(w.all_settled());
  EXPECT_EQ(w.arrived_count(), w.states().size());
  EXPECT_EQ(w.metrics().collisions, 0u);
  for (std::size_t i = 0; i < w.states().size(); ++i) {
    const Pose2& at = w.states()[i].pose;
    const Pose2& goal = w.setups()[i].goal;
    EXPECT_LT(std::hypot(at.x - goal.x, at.y - goal.y), 0.03)
        << "robot " << w.states()[i].id << " ends off its goal";
  }
}

/// Two troops of three meeting head-on, alike in all but their ids.
inline Scenario twin_troops(TroopId first, TroopId second) {
  const std::string yaml =
      "name: twins\n"
      "dt: 0.05\n"
      "time_limit: 150\n"
      "strategy: lorenz\n"
      "troops:\n"
      "  - id: " +
      std::to_string(first) +
      "\n"
      "    robots: [1, 2, 3]\n"
      "    start: {x: -1.0, y: 0.0}\n"
      "    target: {x: 1.0, y: 0.0}\n"
      "    cruise_speed: 0.08\n"
      "    formation: {shape: wedge, spacing: 0.12}\n"
      "  - id: " +
      std::to_string(second) +
      "\n"
      "    robots: [4, 5, 6]\n"
      "    start: {x: 1.0, y: 0.0}\n"
      "    target: {x: -1.0, y: 0.0}\n"
      "    cruise_speed: 0.08\n"
      "    formation: {shape: wedge, spacing: 0.12}\n";
  return parse_scenario(yaml, "twins.yaml");
}

}  // namespace shoal::test
