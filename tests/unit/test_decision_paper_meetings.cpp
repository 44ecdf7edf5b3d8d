// The two-leader decision in the paper's meetings (head-on under delayed
// samples and either stepping order, oblique, same direction): the priority
// invariants hold at every tick, the decision stays latched even when the
// scores flip, and the split troop rejoins with every robot on its goal.
#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "control/drive.h"
#include "decision_harness.h"
#include "method/risk.h"

namespace shoal {
namespace {

using namespace test;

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
  const Scenario s = shipped_scenario("paper-head-on");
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
    const Scenario s = shipped_scenario("paper-oblique");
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
  const Scenario s = shipped_scenario("paper-same-direction");
  Harness h(s);
  h.run();
  check_two_leader_run(h, 2, 1);
  expect_everyone_home(h);
}

TEST(Decision, SteppingOrderDoesNotChangeTheRun) {
  const Scenario s = shipped_scenario("paper-head-on");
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
  const Scenario s = shipped_scenario("paper-head-on");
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
  const Scenario s = shipped_scenario("paper-head-on");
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
  const Scenario s = shipped_scenario("paper-head-on");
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

}  // namespace
}  // namespace shoal
