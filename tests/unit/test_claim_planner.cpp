// Unit tests of core/method/claim_planner: the options of a troop ranked
// below others (docs/method.md "Plan"), each one's feasibility test, and the
// safety fallback, on GroupInfo samples alone (no World, no TroopBrain).
#include <gtest/gtest.h>

#include "method/claim_planner.h"
#include "troop_samples.h"

namespace shoal {
namespace {

ClaimParams cp() {
  return ClaimParams{};
}

/// A wedge of three robots heading for `target` at 0.08 m/s, its claim its
/// nominal one (straight on at cruise).
GroupInfo troop(TroopId id, Vec2 centre, Vec2 target, Tick tick = 9) {
  GroupInfo g = test::wedge_troop(id, centre, target, 1.0, tick);
  g.claim = nominal_claim(g, cp());
  return g;
}

/// The planner's view of troop g at tick g.tick + 1: its hull's robots, straight to its target.
PlanInput input_of(const GroupInfo& g) {
  PlanInput in;
  in.k = g.tick + 1;
  for (const Posture& h : g.hull) in.centres.push_back(h.pose.position());
  in.way = {g.leader_pose.position(), g.target};
  in.cruise = g.cruise_speed;
  return in;
}

// A goes east along y = 0 from x = -1 (its first 10 s end at x = -0.2).
GroupInfo east() {
  return troop(1, {-1.0, 0.0}, {3.0, 0.0});
}

TEST(ClaimPlanner, AClaimThatMeetsNoHigherOneGoesOn) {
  const GroupInfo A = east();
  const GroupInfo B = troop(2, {0.0, 2.0}, {2.0, 2.0});  // parallel, 2 m away
  const PlanChoice c = plan_below(input_of(B), B, {&A}, {}, -1, cp());
  EXPECT_EQ(c.option, PlanOption::go_on);
  EXPECT_LT(c.speed_cap, 0);
}

TEST(ClaimPlanner, ATroopThatWouldComeToRestInAHigherTroopsWaySlowsDown) {
  // B heads north across A's way at x = 0.5: at cruise its 10 s end on A's
  // line (A's claims do not meet it yet, A being far), so it would stand in
  // A's way; three quarters of that speed end short of it.
  const GroupInfo A = east();
  const GroupInfo B = troop(2, {0.5, -0.92}, {0.5, 3.0});
  const PlanInput in = input_of(B);
  EXPECT_TRUE(rests_in_way(going_claim(in, in.cruise, cp()), in, B, {&A}, cp()));
  const PlanChoice c = plan_below(in, B, {&A}, {}, -1, cp());
  EXPECT_EQ(c.option, PlanOption::slow_down);
  EXPECT_GT(c.speed_cap, 0);
  EXPECT_LT(c.speed_cap, in.cruise);
  EXPECT_FALSE(rests_in_way(going_claim(in, c.speed_cap, cp()), in, B, {&A}, cp()));
}

TEST(ClaimPlanner, ATroopThatMeetsAHigherClaimAtEverySpeedWaits) {
  // B stands just short of A's way as A comes by: any motion north meets A.
  const GroupInfo A = troop(1, {-0.3, 0.0}, {3.0, 0.0});
  const GroupInfo B = troop(2, {0.0, -0.38}, {0.0, 3.0});
  const PlanChoice c = plan_below(input_of(B), B, {&A}, {}, -1, cp());
  EXPECT_EQ(c.option, PlanOption::wait);
  EXPECT_EQ(c.speed_cap, 0);
  EXPECT_EQ(c.against, 1u);
}

TEST(ClaimPlanner, WhenNothingIsClearTheTroopStandsEvenInAHigherWay) {
  // The safety fallback: B already stands on A's line, A's claim upon it.
  const GroupInfo A = troop(1, {-0.6, 0.0}, {3.0, 0.0});
  const GroupInfo B = troop(2, {0.0, 0.0}, {0.0, -3.0});
  const PlanChoice c = plan_below(input_of(B), B, {&A}, {}, -1, cp());
  EXPECT_EQ(c.option, PlanOption::wait);
  EXPECT_EQ(c.against, 1u);
}

TEST(ClaimPlanner, ATroopGoingTheSameWayAheadOfAHigherOneGoesOn) {
  // B ahead of A on A's line, both eastward: A comes up behind it, so B may
  // come to rest in A's way (A goes round a troop that stands).
  const GroupInfo A = troop(1, {-2.0, 0.0}, {3.0, 0.0});
  const GroupInfo B = troop(2, {0.5, 0.0}, {2.5, 0.0});
  EXPECT_EQ(plan_below(input_of(B), B, {&A}, {}, -1, cp()).option, PlanOption::go_on);
}

TEST(ClaimPlanner, NewSpaceMustBeClearOfALowerTroopAlreadyOnItsWay) {
  // B waited (previous speed 0); C, ranked below it, now crosses B's way
  // ahead of it. B may not take that space from C; as long as it held
  // nothing back, it would.
  const GroupInfo B = troop(2, {0.0, -0.6}, {0.0, 3.0});
  const GroupInfo C = troop(3, {-0.5, 0.0}, {3.0, 0.0});
  const PlanInput in = input_of(B);
  EXPECT_EQ(plan_below(in, B, {}, {&C}, -1, cp()).option, PlanOption::go_on);
  const PlanChoice held = plan_below(in, B, {}, {&C}, 0, cp());
  EXPECT_NE(held.option, PlanOption::go_on);
  const double speed = held.speed_cap < 0 ? in.cruise : held.speed_cap;
  EXPECT_FALSE(claims_conflict_at_rest(going_claim(in, speed, cp()), C.claim));
}

TEST(ClaimPlanner, ALowerTroopThatStandsHoldsNoSpace) {
  // C stands on B's way: B goes on (and round it), rather than both waiting.
  const GroupInfo B = troop(2, {0.0, -0.6}, {0.0, 3.0});
  GroupInfo C = troop(3, {0.0, 0.2}, {3.0, 0.2});
  C.claim = stopped_claim({{0.0, 0.2}, {-0.1, 0.28}, {-0.1, 0.12}}, C.tick, cp());
  ASSERT_TRUE(is_standing_claim(C.claim, cp()));
  EXPECT_EQ(plan_below(input_of(B), B, {}, {&C}, 0, cp()).option, PlanOption::go_on);
}

TEST(ClaimPlanner, ClaimsThatComeToRestTogetherConflictWhateverTheirTimes) {
  // Two claims whose entries never share a tick, but whose ends overlap.
  const Region here = octagon_around({{0.0, 0.0}}, 0.1);
  const Claim early{{{0, 5, octagon_around({{-1.0, 0.0}}, 0.1)}, {5, 6, here}}};
  const Claim late{{{6, 10, octagon_around({{1.0, 0.0}}, 0.1)}, {10, 11, here}}};
  EXPECT_FALSE(claims_conflict(early, late));
  EXPECT_TRUE(claims_conflict_at_rest(early, late));
}

TEST(ClaimPlanner, EndingAtItsOwnTargetInAHigherWayIsAllowed) {
  // B's target lies on A's line, 0.3 m ahead of B: it ends there, and A goes round it.
  const GroupInfo A = troop(1, {-2.5, 0.0}, {3.0, 0.0});
  const GroupInfo B = troop(2, {0.0, -0.3}, {0.0, 0.0});
  const PlanInput in = input_of(B);
  EXPECT_FALSE(rests_in_way(going_claim(in, in.cruise, cp()), in, B, {&A}, cp()));
}

TEST(ClaimPlanner, TheRemainingWayHoldsTheWayToTheTargetAndTheFormationThere) {
  const GroupInfo A = east();
  const auto way = remaining_way(A, cp());
  const auto in = [&](Vec2 x) {
    for (const Region& r : way)
      if (region_contains(r, x)) return true;
    return false;
  };
  EXPECT_TRUE(in({0.0, 0.0}));
  EXPECT_TRUE(in({3.0, 0.0}));
  EXPECT_TRUE(in({3.0, 0.2}));    // a goal turned across the way
  EXPECT_FALSE(in({0.0, 0.22}));  // beside the way, short of the target
  EXPECT_FALSE(in({3.5, 0.0}));
}

}  // namespace
}  // namespace shoal
