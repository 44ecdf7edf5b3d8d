// The two-leader decision (docs/algorithm.md "Priority"), driven through real
// TroopBrains stepping a World in-process: one brain per robot, the leader's
// LocalInfo of tick k handed to its troop for k + 1, and each leader's
// GroupInfo of tick k handed to the other leader for k + 1 unless a
// configurable delay holds it back. A leader that lacks its peer's sample for
// k - 1 is stepped without it (Observation::groups_prev misses that peer) and
// must hold. At every tick: never two priority troops, never two splits, the
// priority troop unchanged, the decision latched until the risk clears.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "control/drive.h"
#include "method/risk.h"
#include "method/troop_brain.h"
#include "scenario/scenario_loader.h"
#include "world/world.h"

namespace shoal {
namespace {

Scenario load(const std::string& name) {
  return load_scenario_file(std::string(SHOAL_SOURCE_DIR) + "/scenarios/" + name);
}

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
TroopId obeyed_priority(const LocalInfo& l) {
  if (!l.risk) return 0;
  return l.priority ? l.troop : l.peer;
}

bool same_plan(const LocalInfo& a, const LocalInfo& b) {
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

/// The priority invariants (docs/algorithm.md "Priority") at every tick of a two-troop run.
/// `priority` is the troop that must get priority.
void check_two_leader_run(const Harness& h, TroopId priority, TroopId other) {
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
std::optional<Tick> first_risk(const Harness& h, TroopId t) {
  for (Tick k = 0; k < h.locals().size(); ++k)
    if (h.locals()[k].at(t).risk) return k;
  return std::nullopt;
}

bool saw_mode(const Harness& h, TroopId t, TroopMode m) {
  for (const auto& l : h.locals())
    if (l.at(t).mode == m) return true;
  return false;
}

void expect_everyone_home(const Harness& h) {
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

// ---------------------------------------------------------------- head-on

struct DelayCase {
  const char* name;
  Tick extra;     ///< ticks a delayed sample is late
  Tick period;    ///< every period-th sample is delayed ...
  Tick phase_12;  ///< ... from troop 1 to troop 2 when (stamp + phase) % period == 0
  Tick phase_21;  ///< ... from troop 2 to troop 1
  bool reverse;   ///< stepping order within a tick
};

class DecisionHeadOn : public ::testing::TestWithParam<DelayCase> {};

TEST_P(DecisionHeadOn, NeverTwoPriorityTroopsAndTheDecisionIsLatched) {
  const DelayCase& c = GetParam();
  const Scenario s = load("paper-head-on.yaml");
  Harness h(s);
  h.reverse = c.reverse;
  if (c.extra > 0)
    h.delay = [c](TroopId from, TroopId, Tick stamp) -> Tick {
      const Tick phase = from == 1 ? c.phase_12 : c.phase_21;
      return (stamp + phase) % c.period == 0 ? c.extra : 0;
    };
  h.run();
  // Troop 2 is faster (f larger): it has priority; troop 1 bypasses it.
  check_two_leader_run(h, 2, 1);
  const auto r1 = first_risk(h, 1), r2 = first_risk(h, 2);
  ASSERT_TRUE(r1 && r2);
  EXPECT_TRUE(saw_mode(h, 1, TroopMode::bifurcation));
  EXPECT_TRUE(saw_mode(h, 1, TroopMode::unification));
  if (c.extra == 0) {
    // Both decide at once, from the same pair of samples, and see the risk
    // clear at once too.
    EXPECT_EQ(*r1, *r2);
    for (Tick k = 0; k < h.locals().size(); ++k)
      EXPECT_EQ(h.locals()[k].at(1).risk, h.locals()[k].at(2).risk) << "tick " << k;
  } else {
    // One leader decided first; the other, which lacked its peer's sample,
    // held and then inherited the echoed decision (same epoch, checked above).
    const Tick first = std::min(*r1, *r2), late = std::max(*r1, *r2);
    EXPECT_EQ(late, first + c.extra) << "risk at " << *r1 << " (troop 1), " << *r2 << " (troop 2)";
    const TroopId inheritor = *r1 > *r2 ? 1 : 2;
    const LocalInfo& l = h.locals()[late].at(inheritor);
    EXPECT_EQ(l.epoch, first + 1) << "the inheritor re-decided instead of inheriting";
  }
  expect_everyone_home(h);
}

std::string delay_case_name(const ::testing::TestParamInfo<DelayCase>& info) {
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(
    Decision, DecisionHeadOn,
    // "Troop1Late": troop 1's sample of tick 0 (the first that shows the risk)
    // reaches troop 2 late, then one in every `period` of each troop's samples.
    ::testing::Values(DelayCase{"NoDelayForward", 0, 1, 0, 0, false},
                      DelayCase{"NoDelayReverse", 0, 1, 0, 0, true},
                      DelayCase{"Delay1Troop1LateForward", 1, 4, 0, 2, false},
                      DelayCase{"Delay1Troop1LateReverse", 1, 4, 0, 2, true},
                      DelayCase{"Delay1Troop2LateForward", 1, 4, 2, 0, false},
                      DelayCase{"Delay1Troop2LateReverse", 1, 4, 2, 0, true},
                      DelayCase{"Delay3Troop1LateForward", 3, 6, 0, 3, false},
                      DelayCase{"Delay3Troop1LateReverse", 3, 6, 0, 3, true},
                      DelayCase{"Delay3Troop2LateForward", 3, 6, 3, 0, false},
                      DelayCase{"Delay3Troop2LateReverse", 3, 6, 3, 0, true}),
    delay_case_name);

TEST(Decision, InvariantsHoldInTheObliqueMeeting) {
  for (const Tick extra : {Tick{0}, Tick{3}}) {
    SCOPED_TRACE("delay " + std::to_string(extra));
    const Scenario s = load("paper-oblique.yaml");
    Harness h(s);
    if (extra > 0)
      h.delay = [extra](TroopId from, TroopId, Tick stamp) -> Tick {
        return (stamp + (from == 1 ? 0 : 3)) % 6 == 0 ? extra : 0;
      };
    h.run();
    // Troop 2 (faster, 0.10 m/s) has priority.
    check_two_leader_run(h, 2, 1);
    EXPECT_TRUE(first_risk(h, 1) && first_risk(h, 2));
    expect_everyone_home(h);
  }
}

TEST(Decision, SameDirectionMeetingKeepsOneDecision) {
  const Scenario s = load("paper-same-direction.yaml");
  Harness h(s);
  h.run();
  check_two_leader_run(h, 2, 1);
  expect_everyone_home(h);
}

TEST(Decision, SteppingOrderDoesNotChangeTheRun) {
  const Scenario s = load("paper-head-on.yaml");
  Harness fwd(s), rev(s);
  rev.reverse = true;
  fwd.run();
  rev.run();
  ASSERT_EQ(fwd.world().tick(), rev.world().tick());
  for (std::size_t i = 0; i < fwd.world().states().size(); ++i)
    EXPECT_EQ(fwd.world().states()[i].pose, rev.world().states()[i].pose);
  for (Tick k = 0; k < fwd.locals().size(); ++k)
    for (TroopId t : {1u, 2u}) EXPECT_TRUE(same_plan(fwd.locals()[k].at(t), rev.locals()[k].at(t)));
}

TEST(Decision, LatchedEvenWhenTheScoresFlip) {
  // After the decision (troop 2 priority, taken at tick 1 from the tick-0
  // samples), every sample a leader receives is rewritten so that a fresh
  // decision would give troop 1 priority: troop 2 sees troop 1 with a huge
  // consumed energy, troop 1 sees troop 2 with no cruise speed.
  const Scenario s = load("paper-head-on.yaml");
  Harness h(s);
  Tick flip_from = std::numeric_limits<Tick>::max();
  h.tamper = [&](GroupInfo& g, TroopId) {
    if (g.tick < flip_from) return;
    if (g.troop == 1) g.energy = 10.0 * g.size * s.energy.e0;
    if (g.troop == 2) g.cruise_speed = 0;
  };
  h.tick();  // tick 0: nothing to decide from yet
  h.tick();  // tick 1: the decision
  ASSERT_TRUE(h.locals()[1].at(1).risk && h.locals()[1].at(2).risk);
  ASSERT_TRUE(h.locals()[1].at(2).priority);
  flip_from = 1;
  h.run();
  // The scores did flip: either leader, deciding afresh, would pick troop 1.
  const double v_ceiling = speed_ceiling(0, s.drive);
  bool flipped = false;
  for (Tick k = 2; k < h.locals().size(); ++k) {
    if (!h.locals()[k].at(1).risk) break;
    for (TroopId t : {1u, 2u}) {
      const GroupInfo& own = h.groups()[k - 1].at(t);
      for (const GroupInfo& peer : h.received()[k].at(t)) {
        EXPECT_EQ(priority_troop(own, peer, v_ceiling, s.energy.e0, {}), 1u) << "tick " << k;
        flipped = true;
      }
    }
  }
  EXPECT_TRUE(flipped);
  check_two_leader_run(h, 2, 1);
  expect_everyone_home(h);
}

TEST(Decision, SingletonsRejoinAndEveryRobotEndsOnItsGoal) {
  const Scenario s = load("paper-head-on.yaml");
  Harness h(s);
  h.run();
  // Troop 1 split, unified and came back to maintenance (reaching) before the end.
  Tick unified = 0, reached = 0;
  for (Tick k = 0; k < h.locals().size(); ++k) {
    const TroopMode m = h.locals()[k].at(1).mode;
    if (m == TroopMode::unification && !unified) unified = k;
    if (m == TroopMode::reaching && !reached) reached = k;
  }
  ASSERT_GT(unified, 0u);
  ASSERT_GT(reached, unified);
  // Once reaching, the plan has no roles: every robot back on its own slot.
  EXPECT_TRUE(h.locals()[reached].at(1).assignments.empty());
  EXPECT_TRUE(h.locals()[reached].at(1).subleaders.empty());
  expect_everyone_home(h);
  // The leader of troop 1 arrives last (it ends on the final step); troop 2 long before.
  const TroopMode last = h.locals().back().at(1).mode;
  EXPECT_TRUE(last == TroopMode::reaching || last == TroopMode::arrived) << to_string(last);
  EXPECT_EQ(h.locals().back().at(2).mode, TroopMode::arrived);
}

TEST(Decision, SingletonSetGoesToItsSlotAndRejoins) {
  const Scenario s = load("paper-head-on.yaml");
  Harness h(s);
  h.run();
  // During unification some robot is a proximity set of its own (head-on, the
  // right-hand subgroup is a single robot); it is sent straight to its slot of
  // the initial formation.
  std::optional<RobotId> singleton;
  for (const auto& tick : h.locals()) {
    const LocalInfo& l = tick.at(1);
    if (l.mode != TroopMode::unification) continue;
    std::map<std::uint32_t, std::vector<const Assignment*>> sets;
    for (const Assignment& a : l.assignments) sets[a.set].push_back(&a);
    EXPECT_EQ(l.assignments.size(), 4u);
    EXPECT_GE(sets.size(), 2u);
    for (const auto& [set, members] : sets)
      if (members.size() == 1 && members.front()->role == Role::slot)
        singleton = members.front()->robot;
  }
  ASSERT_TRUE(singleton) << "no set of one robot during unification";
  // It rejoined: the troop ends as one, every robot within 0.03 m of its goal.
  const World& w = h.world();
  const std::size_t i = w.index_of(*singleton);
  const Pose2& at = w.states()[i].pose;
  EXPECT_LT(std::hypot(at.x - w.setups()[i].goal.x, at.y - w.setups()[i].goal.y), 0.03);
  expect_everyone_home(h);
}

// ------------------------------------------- geometries of the sweep

/// Two wedge troops as `shoal sweep` builds a cell (its numbers, rounded).
Scenario two_wedges(int n1, const std::string& start1, const std::string& target1, double v1,
                    int n2, const std::string& start2, const std::string& target2, double v2) {
  auto troop = [](int id, int first, int n, const std::string& start, const std::string& target,
                  double v) {
    std::string robots;
    for (int i = 0; i < n; ++i) robots += (i ? ", " : "") + std::to_string(first + i);
    return "  - id: " + std::to_string(id) + "\n    robots: [" + robots + "]\n    start: " + start +
           "\n    target: " + target + "\n    cruise_speed: " + std::to_string(v) +
           "\n    formation: {shape: wedge, spacing: 0.12}\n";
  };
  const std::string yaml = "name: cell\ndt: 0.05\ntime_limit: 90\nstrategy: lorenz\ntroops:\n" +
                           troop(1, 1, n1, start1, target1, v1) +
                           troop(2, 101, n2, start2, target2, v2);
  return parse_scenario(yaml, "cell.yaml");
}

/// Distinct decision epochs a troop's leader took or obeyed over the run.
std::set<std::uint64_t> epochs_of(const Harness& h, TroopId t) {
  std::set<std::uint64_t> out;
  for (const auto& l : h.locals())
    if (l.at(t).risk) out.insert(l.at(t).epoch);
  return out;
}

bool saw_maneuver(const Harness& h, TroopId t, Maneuver m) {
  for (const auto& l : h.locals())
    if (l.at(t).maneuver == m) return true;
  return false;
}

TEST(Decision, CrossingTroopThatCannotStopShortTakesPriority) {
  // Sweep cell 90 deg, ratio 2, 6+6: troop 2 (0.05 m/s, lower f) starts with its
  // front already in troop 1's corridor; troop 1 (0.10 m/s) can still stop.
  const Scenario s =
      two_wedges(6, "{x: -1.02, y: -0.06, heading: 0}", "{x: 1.68, y: -0.06}", 0.10, 6,
                 "{x: 0.06, y: -0.42, heading: 1.5707963267948966}", "{x: 0.06, y: 1.68}", 0.05);
  for (const Tick extra : {Tick{0}, Tick{3}}) {
    SCOPED_TRACE("delay " + std::to_string(extra));
    Harness h(s);
    if (extra > 0)
      h.delay = [extra](TroopId from, TroopId, Tick stamp) -> Tick {
        return (stamp + (from == 1 ? 0 : 2)) % 5 == 0 ? extra : 0;
      };
    h.run();
    ASSERT_TRUE(first_risk(h, 1));
    const LocalInfo& first = h.locals()[*first_risk(h, 1)].at(1);
    EXPECT_GT(first.f_self, first.f_peer) << "troop 1 has the larger f ...";
    check_two_leader_run(h, 2, 1);  // ... and yet troop 2 goes first
    EXPECT_TRUE(saw_maneuver(h, 1, Maneuver::yield));
    expect_everyone_home(h);
  }
}

TEST(Decision, ConvergingSameDirectionYieldsOnceAndTheRiskIsNotRaisedAgain) {
  // Sweep cell 45 deg, ratio 1, 3+4: equal f, troop 1 has priority; troop 2
  // converges on its line from outside its corridor.
  const Scenario s =
      two_wedges(3, "{x: -1.12, y: 0, heading: 0}", "{x: 1.58, y: 0}", 0.10, 4,
                 "{x: -0.7212489168102787, y: -0.8061017305526643, heading: 0.7853981633974483}",
                 "{x: 1.1879393923934001, y: 1.103086578651014}", 0.10);
  Harness h(s);
  h.run();
  check_two_leader_run(h, 1, 2);
  EXPECT_TRUE(saw_maneuver(h, 2, Maneuver::yield));
  EXPECT_FALSE(saw_mode(h, 2, TroopMode::bifurcation));
  // One decision, cleared once P has passed: after it nobody raises the risk again.
  EXPECT_EQ(epochs_of(h, 1).size(), 1u);
  EXPECT_EQ(epochs_of(h, 2).size(), 1u);
  expect_everyone_home(h);
}

TEST(Decision, TroopAheadThatCannotGetOutOfTheWayKeepsGoing) {
  // Sweep cell 330 deg, ratio 2, 6+6: troop 2 (0.05 m/s) starts 0.3 m ahead of
  // troop 1 (0.10 m/s), inside its corridor: it cannot clear it before troop 1
  // catches up, so it keeps priority and troop 1 follows, until troop 2 has
  // parked clear of troop 1's way.
  const Scenario s =
      two_wedges(6, "{x: -1.02, y: -0.06, heading: 0}", "{x: 1.68, y: -0.06}", 0.10, 6,
                 "{x: -0.3937306695894643, y: 0.15803847577293395, heading: 5.759586531581287}",
                 "{x: 1.4249226783578564, y: -0.8919615242270671}", 0.05);
  Harness h(s);
  h.run();
  ASSERT_TRUE(first_risk(h, 1));
  const LocalInfo& first = h.locals()[*first_risk(h, 1)].at(1);
  EXPECT_GT(first.f_self, first.f_peer);
  check_two_leader_run(h, 2, 1);
  EXPECT_TRUE(saw_maneuver(h, 1, Maneuver::follow));
  expect_everyone_home(h);
}

// ---------------------------------------------------------------- ties

Scenario twin_troops(TroopId first, TroopId second) {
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

TEST(Decision, PriorityTieGoesToTheLowerTroopId) {
  const std::vector<std::pair<TroopId, TroopId>> orders = {{1, 2}, {9, 4}};
  for (const auto& [first, second] : orders) {
    SCOPED_TRACE("troops " + std::to_string(first) + " then " + std::to_string(second));
    const Scenario s = twin_troops(first, second);
    const TroopId low = std::min(first, second), high = std::max(first, second);
    Harness h(s);
    h.run();
    const auto r_low = first_risk(h, low), r_high = first_risk(h, high);
    ASSERT_TRUE(r_low && r_high);
    ASSERT_EQ(*r_low, *r_high);
    const LocalInfo& a = h.locals()[*r_low].at(low);
    const LocalInfo& b = h.locals()[*r_low].at(high);
    // The same score on both sides (same speed, distance, size, energy) ...
    EXPECT_EQ(a.f_self, a.f_peer);
    EXPECT_EQ(b.f_self, b.f_peer);
    // ... and the lower troop id has priority, in both leaders' eyes.
    EXPECT_TRUE(a.priority);
    EXPECT_FALSE(b.priority);
    check_two_leader_run(h, low, high);
    EXPECT_TRUE(saw_mode(h, high, TroopMode::bifurcation));
    expect_everyone_home(h);
  }
}

// ---------------------------------------------------------------- inheritance

/// A fresh brain for a troop's leader, stepped once at tick 0 (it publishes its
/// first GroupInfo), and the states it was stepped with.
struct FreshLeader {
  FreshLeader(const Scenario& sc, RobotId id)
      : s(sc), brain(sc, id), world(World::from_scenario(sc)) {
    Observation obs = observe(0);
    const Decision d = brain.step(obs);
    EXPECT_TRUE(d.local && d.group);
    EXPECT_FALSE(d.local->risk);
    first = *d.group;
  }
  Observation observe(Tick k) const {
    Observation obs;
    obs.tick = k;
    for (RobotId r : brain.troop_robots()) {
      RobotState st = world.states()[world.index_of(r)];
      st.tick = k;
      obs.troop.push_back(st);
    }
    return obs;
  }
  Decision step(Tick k, std::vector<GroupInfo> peers) {
    Observation obs = observe(k);
    obs.groups_prev = std::move(peers);
    const Decision d = brain.step(obs);
    EXPECT_TRUE(d.local && d.group);
    return d;
  }
  const Scenario& s;
  TroopBrain brain;
  World world;
  GroupInfo first;
};

TEST(Decision, EchoedDecisionIsInheritedByALeaderWithoutOne) {
  const Scenario s = load("paper-head-on.yaml");
  // Troop 2's real first sample: in risk with troop 1, and with the larger f.
  const GroupInfo peer0 = FreshLeader(s, 5).first;
  ASSERT_EQ(peer0.troop, 2u);
  {
    SCOPED_TRACE("no echo: troop 1 decides itself, troop 2 has priority");
    FreshLeader l(s, 1);
    const Decision d = l.step(1, {peer0});
    EXPECT_TRUE(d.local->risk);
    EXPECT_EQ(d.local->epoch, 2u);  // the tick it was taken + 1
    EXPECT_FALSE(d.local->priority);
    EXPECT_EQ(d.group->decision_priority, 2u);
  }
  {
    SCOPED_TRACE("an echo that gives troop 1 priority, against f: inherited");
    FreshLeader l(s, 1);
    GroupInfo g = peer0;
    g.decision_epoch = 1;
    g.decision_peer = 1;
    g.decision_priority = 1;
    const Decision d = l.step(1, {g});
    EXPECT_TRUE(d.local->risk);
    EXPECT_EQ(d.local->peer, 2u);
    EXPECT_EQ(d.local->epoch, 1u);
    EXPECT_TRUE(d.local->priority);
    EXPECT_EQ(d.local->mode, TroopMode::maintenance);
    EXPECT_EQ(d.local->maneuver, Maneuver::none);
    EXPECT_TRUE(d.local->assignments.empty());
    // It echoes what it obeys.
    EXPECT_EQ(d.group->decision_epoch, 1u);
    EXPECT_EQ(d.group->decision_peer, 2u);
    EXPECT_EQ(d.group->decision_priority, 1u);
  }
  {
    SCOPED_TRACE("an echo that gives troop 2 priority: inherited with its epoch");
    FreshLeader l(s, 1);
    GroupInfo g = peer0;
    g.decision_epoch = 1;
    g.decision_peer = 1;
    g.decision_priority = 2;
    const Decision d = l.step(1, {g});
    EXPECT_TRUE(d.local->risk);
    EXPECT_EQ(d.local->epoch, 1u);
    EXPECT_FALSE(d.local->priority);
    EXPECT_EQ(d.local->maneuver, Maneuver::pending);  // far yet: the bypass is planned
    EXPECT_EQ(d.group->decision_priority, 2u);
  }
  {
    SCOPED_TRACE("an echo about another troop is not ours: decided afresh");
    FreshLeader l(s, 1);
    GroupInfo g = peer0;
    g.decision_epoch = 1;
    g.decision_peer = 7;
    g.decision_priority = 7;
    const Decision d = l.step(1, {g});
    EXPECT_TRUE(d.local->risk);
    EXPECT_EQ(d.local->epoch, 2u);
    EXPECT_FALSE(d.local->priority);
  }
}

TEST(Decision, EchoIsInheritedWithoutGeometricRiskAndNotAfterItCleared) {
  const Scenario s = load("paper-head-on.yaml");
  FreshLeader l(s, 1);
  // A peer far away and moving away: no geometric risk at all.
  GroupInfo far;
  far.troop = 2;
  far.leader = 5;
  far.tick = 0;
  far.leader_pose = {30.0, 30.0, 0.7853981633974483};
  far.leader_twist = {0.1, 0};
  far.centroid = {30.0, 30.0};
  far.hull = {{5, far.leader_pose}};
  far.size = 3;
  far.cruise_speed = 0.1;
  far.initial_distance = 2.6;
  far.remaining_distance = 2.0;
  const RiskParams rp;
  ASSERT_FALSE(risk_raised(l.first, far, rp));
  // Without an echo: nothing.
  EXPECT_FALSE(l.step(1, {far}).local->risk);
  // With one: inherited, although the geometry shows no risk.
  GroupInfo echo = far;
  echo.decision_epoch = 5;
  echo.decision_peer = 1;
  echo.decision_priority = 2;
  // Each tick gets the peer's sample stamped k - 1.
  const auto at = [&](Tick k) {
    GroupInfo g = echo;
    g.tick = k - 1;
    return g;
  };
  Decision d = l.step(2, {at(2)});
  EXPECT_TRUE(d.local->risk);
  EXPECT_EQ(d.local->epoch, 5u);
  EXPECT_FALSE(d.local->priority);
  // Next tick the risk clears (apart and moving apart) ...
  d = l.step(3, {at(3)});
  EXPECT_FALSE(d.local->risk);
  EXPECT_EQ(d.group->decision_epoch, 0u);
  // ... and the same, cleared, decision is not inherited again ...
  d = l.step(4, {at(4)});
  EXPECT_FALSE(d.local->risk);
  // ... while a newer one is.
  echo.decision_epoch = 9;
  d = l.step(5, {at(5)});
  EXPECT_TRUE(d.local->risk);
  EXPECT_EQ(d.local->epoch, 9u);
}

TEST(Decision, LeaderWithoutItsPeersSampleHolds) {
  const Scenario s = load("paper-head-on.yaml");
  FreshLeader peer(s, 5);
  FreshLeader l(s, 1);
  // Tick 1 without the peer's sample of tick 0: no decision.
  Decision d = l.step(1, {});
  EXPECT_FALSE(d.local->risk);
  EXPECT_EQ(d.group->decision_epoch, 0u);
  // Tick 2 with the peer's sample of tick 1: decides.
  const GroupInfo peer1 = *peer.step(1, {}).group;
  ASSERT_EQ(peer1.tick, 1u);
  d = l.step(2, {peer1});
  ASSERT_TRUE(d.local->risk);
  const LocalInfo decided = *d.local;
  // Tick 3 without it again: the decision and the plan are held, not dropped.
  d = l.step(3, {});
  EXPECT_TRUE(same_plan(*d.local, decided));
  EXPECT_EQ(d.group->decision_epoch, decided.epoch);
}

// ---------------------------------------------------------------- stale samples

TEST(Decision, StaleSampleTakesNoDecision) {
  const Scenario s = load("paper-head-on.yaml");
  const GroupInfo peer0 = FreshLeader(s, 5).first;
  FreshLeader l(s, 1);
  EXPECT_FALSE(l.step(1, {}).local->risk);
  // At tick 2 it has only the peer's sample of tick 0, not of tick 1: it must hold.
  const Decision d = l.step(2, {peer0});
  EXPECT_FALSE(d.local->risk) << "decided from a stale sample (stamped 0 at tick 2)";
  EXPECT_EQ(d.group->decision_epoch, 0u);
}

TEST(Decision, StaleSamplesNeverGiveTwoSplits) {
  Scenario s = twin_troops(1, 2);
  // Far apart, so that the risk shows up only after a few seconds of driving
  // (the scores have moved by then).
  s.troops[0].start = {-2.5, 0.0, 0.0};
  s.troops[0].target = {2.0, 0.0};
  s.troops[1].start = {2.5, 0.0, 3.141592653589793};
  s.troops[1].target = {-2.0, 0.0};
  Harness h(s);
  h.stale = true;  // what realtime mode hands a leader: the newest sample not after k - 1
  h.delay = [](TroopId from, TroopId, Tick) -> Tick { return from == 2 ? 1 : 0; };
  h.run();
  check_two_leader_run(h, 1, 2);
  expect_everyone_home(h);
}

}  // namespace
}  // namespace shoal

namespace shoal {
namespace {

// Troop 1 heads east through the spot where troop 2 has already parked;
// troop 3, far to the north, makes it a run of more than two troops.
Scenario parked_on_the_way() {
  return parse_scenario(
      "name: parked-on-the-way\ndt: 0.05\ntime_limit: 90\nstrategy: lorenz\ntroops:\n"
      "  - id: 1\n    robots: [1, 2, 3]\n    start: {x: -1.5, y: 0.0}\n"
      "    target: {x: 2.2, y: 0.0}\n    cruise_speed: 0.08\n"
      "    formation: {shape: wedge, spacing: 0.12}\n"
      "  - id: 2\n    robots: [4, 5, 6]\n    start: {x: 0.95, y: 0.0}\n"
      "    target: {x: 1.1, y: 0.0}\n    cruise_speed: 0.08\n"
      "    formation: {shape: wedge, spacing: 0.12}\n"
      "  - id: 3\n    robots: [7, 8, 9]\n    start: {x: -1.5, y: 3.0}\n"
      "    target: {x: 2.2, y: 3.0}\n    cruise_speed: 0.08\n"
      "    formation: {shape: wedge, spacing: 0.12}\n",
      "parked-on-the-way.yaml");
}

}  // namespace

TEST(Decision, ATroopGoesRoundAParkedOneInFormationAndEndsOnItsGoals) {
  const Scenario s = parked_on_the_way();
  Harness h(s);
  h.run();
  const World& w = h.world();
  for (const RobotState& st : w.states()) EXPECT_TRUE(st.arrived) << "robot " << st.id;
  // Troop 1 never splits: a parked troop is gone round on a planned path, not
  // with a Lorenz lobe timed on its (nil) speed.
  std::size_t split = 0;
  double aside = 0;  // how far troop 1's leader left the straight line y = 0
  for (const auto& locals : h.locals()) {
    if (!locals.count(1)) continue;
    const LocalInfo& l = locals.at(1);
    split += l.mode == TroopMode::bifurcation;
    aside = std::max(aside, std::abs(l.leader_pose.y));
  }
  EXPECT_GT(aside, 0.15) << "troop 1 never went round the parked troop";
  EXPECT_EQ(split, 0u) << "ticks troop 1 spent split";
  EXPECT_EQ(w.metrics().collisions, 0u);
  // Round it with room: the detour keeps troop 1's formation radius and a body
  // from each parked robot (the closest pass is a follower's).
  EXPECT_GT(w.metrics().min_distance_inter, 2 * s.drive.body_radius + 0.02);
}

}  // namespace shoal

namespace shoal {

/// Robot `self`'s command at tick 1 when troop 1 (of parked_on_the_way) is
/// reuniting with `plan` as its roles, its leader (robot 1) standing `ahead`
/// metres east of its start.
Twist reuniting_command(const Scenario& s, RobotId self, const std::vector<Assignment>& plan,
                        double ahead = 0) {
  const World w = World::from_scenario(s);
  TroopBrain b(s, self);
  Observation obs;
  for (RobotId r : b.troop_robots()) obs.troop.push_back(w.states()[w.index_of(r)]);
  b.step(obs);  // tick 0: the plan it acts on comes from tick 1 on
  obs.tick = 1;
  for (RobotState& st : obs.troop) st.tick = 1;
  obs.troop[0].pose.x += ahead;
  LocalInfo l;
  l.troop = 1;
  l.leader = 1;
  l.leader_pose = obs.troop[0].pose;
  l.mode = TroopMode::unification;
  l.assignments = plan;
  obs.local_prev = l;
  return from_wheels(b.step(obs).command.wheels, s.drive.half_axle);
}

Assignment role_of(RobotId robot, Role role) {
  Assignment a;
  a.robot = robot;
  a.role = role;
  return a;
}

TEST(Decision, AReunitingRobotGivenACornerDrivesAtItNotAtItsSlot) {
  const Scenario s = parked_on_the_way();
  // Robot 2, a follower of troop 1, reuniting (set leader of its own set); the
  // leader's plan gives it a corner to its left, round a parked troop.
  const auto command_for = [&](std::optional<Vec2> via) {
    std::vector<Assignment> plan = {role_of(1, Role::route), role_of(2, Role::set_lead),
                                    role_of(3, Role::slot)};
    plan[1].via = via;
    return reuniting_command(s, 2, plan);
  };
  const World w = World::from_scenario(s);
  const Pose2 me = w.states()[w.index_of(2)].pose;
  const Vec2 left = me.position() + 0.3 * Vec2(-std::sin(me.theta), std::cos(me.theta));
  const Vec2 right = me.position() - 0.3 * Vec2(-std::sin(me.theta), std::cos(me.theta));
  const Twist to_left = command_for(left), to_right = command_for(right);
  EXPECT_GT(to_left.w, 0.5) << "does not turn for a corner on its left";
  EXPECT_LT(to_right.w, -0.5) << "does not turn for a corner on its right";
  // Without a corner it keeps to its slot, as before (it stands in it: no turn).
  EXPECT_LT(std::abs(command_for(std::nullopt).w), 0.1);
}

TEST(Decision, AReunitingRobotToldToHoldStops) {
  const Scenario s = parked_on_the_way();
  // Robot 2 reuniting, 0.3 m from a slot that its leader's plan says lies
  // across a moving troop's corridor: it waits; without the hold it drives on.
  const auto command_for = [&](bool hold) {
    std::vector<Assignment> plan = {role_of(1, Role::route), role_of(2, Role::slot),
                                    role_of(3, Role::slot)};
    plan[1].hold = hold;
    return reuniting_command(s, 2, plan, 0.3);  // the leader (and so the slot) 0.3 m on
  };
  const Twist held = command_for(true), free = command_for(false);
  EXPECT_EQ(held.v, 0.0);
  EXPECT_EQ(held.w, 0.0);
  EXPECT_GT(free.v, 0.01) << "the robot does not move for its slot without the hold";
}

}  // namespace shoal

namespace shoal {
namespace {

TEST(Decision, FourTroopsOneParkingBesideAnothersWayAllEndHome) {
  // Four troops whose ways cross, troop 2 parking on its goal beside troop
  // 4's way (a start beside another troop's target, as the generator no
  // longer draws): every robot ends home, with no contact.
  const Scenario s = parse_scenario(
      "name: many-n4-s10\ndt: 0.05\ntime_limit: 240\nseed: 10\nstrategy: lorenz\n"
      "coordinator: off\ntroops:\n"
      "  - id: 1\n"
      "    robots: [101, 102, 103]\n"
      "    start: {x: 0.38821995197947889, y: 1.5857361839764466}\n"
      "    target: {x: -0.66814161308250375, y: -1.4568972541043768}\n"
      "    cruise_speed: 0.071082210131410278\n"
      "    formation: {shape: wedge, spacing: 0.12}\n"
      "  - id: 2\n"
      "    robots: [201, 202, 203]\n"
      "    start: {x: -0.34477664083754322, y: -1.0533115321219471}\n"
      "    target: {x: 0.16223550096193201, y: 0.65864374147333926}\n"
      "    cruise_speed: 0.091732875189862922\n"
      "    formation: {shape: wedge, spacing: 0.12}\n"
      "  - id: 3\n"
      "    robots: [301, 302, 303]\n"
      "    start: {x: -1.2553540029778656, y: 0.76998688776529778}\n"
      "    target: {x: 1.8096015477314049, y: -0.88611753755750511}\n"
      "    cruise_speed: 0.085371039441806504\n"
      "    formation: {shape: wedge, spacing: 0.12}\n"
      "  - id: 4\n"
      "    robots: [401, 402, 403]\n"
      "    start: {x: -0.53108582775433488, y: 1.5814672789115203}\n"
      "    target: {x: 1.0745592830243171, y: -1.6962881060612853}\n"
      "    cruise_speed: 0.095134300103551631\n"
      "    formation: {shape: wedge, spacing: 0.12}\n",
      "many-n4-s10.yaml");
  Harness h(s);
  h.run();
  for (const RobotState& st : h.world().states()) EXPECT_TRUE(st.arrived) << "robot " << st.id;
  EXPECT_EQ(h.world().metrics().collisions, 0u);
  EXPECT_GE(h.world().metrics().min_distance_inter, 2 * s.drive.body_radius + 0.02);
}

}  // namespace
}  // namespace shoal
