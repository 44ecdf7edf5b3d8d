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

// B stands on A's line, A's claim upon it, its own way (south) across A's.
GroupInfo on_east_line() {
  return troop(2, {0.0, 0.0}, {0.0, -3.0});
}

// Whether troop `in` shifted so that its lead stands at `spot` stands in a way of `above`.
bool stands_in_way_at(const PlanInput& in, const Vec2& spot, const GroupInfo& own,
                      const std::vector<const GroupInfo*>& above) {
  std::vector<Vec2> at = in.centres;
  for (Vec2& c : at) c += spot - in.way.front();
  return rests_in_way(stopped_claim(at, in.k, cp()), in, own, above, cp());
}

TEST(ClaimPlanner, ATroopStandingInAHigherWayMakesWayOutOfIt) {
  const GroupInfo A = troop(1, {-0.6, 0.0}, {3.0, 0.0});
  const GroupInfo B = on_east_line();
  const PlanInput in = input_of(B);
  ASSERT_TRUE(stands_in_way_at(in, in.way.front(), B, {&A}));
  const PlanChoice c = plan_below(in, B, {&A}, {}, -1, cp());
  EXPECT_EQ(c.option, PlanOption::make_way);
  EXPECT_EQ(c.against, 1u);
  EXPECT_DOUBLE_EQ(c.speed_cap, in.cruise);
  // South, off A's line, the nearest such spot: it goes on its own way's side.
  EXPECT_LT(c.spot.y(), -0.2);
  EXPECT_LE((c.spot - in.way.front()).norm(),
            kMakeWayDistances[std::size(kMakeWayDistances) - 1] + 1e-9);
  EXPECT_FALSE(stands_in_way_at(in, c.spot, B, {&A}));
  // And the way there meets no claim of A's.
  PlanInput there = in;
  there.way = {in.way.front(), c.spot};
  EXPECT_FALSE(claims_conflict_at_rest(going_claim(there, in.cruise, cp()), A.claim));
}

TEST(ClaimPlanner, ATroopOutOfEveryHigherWayWaitsWhereItStands) {
  // B just short of A's way, held at every speed: where it stands is clear.
  const GroupInfo A = troop(1, {-0.3, 0.0}, {3.0, 0.0});
  const GroupInfo B = troop(2, {0.0, -0.38}, {0.0, 3.0});
  const PlanInput in = input_of(B);
  ASSERT_FALSE(stands_in_way_at(in, in.way.front(), B, {&A}));
  EXPECT_EQ(plan_below(in, B, {&A}, {}, -1, cp()).option, PlanOption::wait);
}

// A higher troop going the same way comes up behind on its way (not kept out
// of), but parks where it parks: standing at its target is standing in its way.
TEST(ClaimPlanner, AHigherTroopGoingTheSameWayParksWhereItParks) {
  const GroupInfo A = troop(1, {-1.5, 0.0}, {0.6, 0.0});
  const auto standing_at = [&](Vec2 centre) {
    const GroupInfo B = troop(2, centre, centre + Vec2(2.4, 0.0));  // east, as A
    const PlanInput in = input_of(B);
    return rests_in_way(stopped_claim(in.centres, in.k, cp()), in, B, {&A}, cp());
  };
  EXPECT_TRUE(standing_at({0.6, 0.1}));    // on A's target
  EXPECT_FALSE(standing_at({-0.5, 0.0}));  // on A's way to it
}

TEST(ClaimPlanner, MakingWayKeepsItsSpotWhileThatStaysClear) {
  const GroupInfo A = troop(1, {-0.6, 0.0}, {3.0, 0.0});
  const GroupInfo B = on_east_line();
  const PlanInput in = input_of(B);
  const PlanChoice first = plan_below(in, B, {&A}, {}, -1, cp());
  ASSERT_EQ(first.option, PlanOption::make_way);
  // A spot farther on the same side, clear too: kept over the nearest one.
  const Vec2 farther = in.way.front() + 1.5 * (first.spot - in.way.front());
  ASSERT_FALSE(stands_in_way_at(in, farther, B, {&A}));
  const PlanChoice kept = plan_below(in, B, {&A}, {}, 0, cp(), {}, farther);
  EXPECT_EQ(kept.option, PlanOption::make_way);
  EXPECT_TRUE(kept.spot.isApprox(farther));
  // A kept spot in A's way is given up for a clear one.
  const PlanChoice renewed = plan_below(in, B, {&A}, {}, 0, cp(), {}, Vec2(0.3, 0.0));
  EXPECT_EQ(renewed.option, PlanOption::make_way);
  EXPECT_TRUE(renewed.spot.isApprox(first.spot));
}

TEST(ClaimPlanner, MakingWayKeepsClearOfTroopsOutsideTheCluster) {
  // A farther off: B has room to make way in several directions.
  const GroupInfo A = troop(1, {-1.2, 0.0}, {3.0, 0.0});
  const GroupInfo B = on_east_line();
  const PlanInput in = input_of(B);
  const auto nearest = make_way_spot(in, B, {&A}, {}, cp());
  ASSERT_TRUE(nearest);
  // A troop outside the cluster stands right there: another spot, clear of it.
  GroupInfo C = troop(3, *nearest, {3.0, -3.0});
  C.claim = stopped_claim({*nearest}, C.tick, cp());
  const auto other = make_way_spot(in, B, {&A}, {&C}, cp());
  ASSERT_TRUE(other);
  EXPECT_FALSE(other->isApprox(*nearest));
  PlanInput there = in;
  there.way = {in.way.front(), *other};
  EXPECT_FALSE(claims_conflict_at_rest(going_claim(there, in.cruise, cp()), C.claim));
  EXPECT_FALSE(stands_in_way_at(in, *other, B, {&A}));
}

TEST(ClaimPlanner, AShiftPastAWreckKeepsItsDistanceOrGetsNoCloser) {
  const std::vector<Vec2> at = {{0, 0}};
  const std::vector<Vec2> wreck = {{0.3, 0.0}};
  const double keep = 0.15;
  EXPECT_TRUE(shift_clear_of_wrecks(at, {0.5, 0}, {}, keep));
  EXPECT_FALSE(shift_clear_of_wrecks(at, {0.5, 0}, wreck, keep));   // through it
  EXPECT_TRUE(shift_clear_of_wrecks(at, {0.5, 0.5}, wreck, keep));  // clear of it
  EXPECT_TRUE(shift_clear_of_wrecks(at, {-0.5, 0}, wreck, keep));   // away from it
  // Closer than keep already: only away.
  const std::vector<Vec2> beside = {{0.25, 0.0}};
  EXPECT_TRUE(shift_clear_of_wrecks(beside, {-0.3, 0}, wreck, keep));
  EXPECT_TRUE(shift_clear_of_wrecks(beside, {0, -0.3}, wreck, keep));  // sideways: away too
  EXPECT_FALSE(shift_clear_of_wrecks(beside, {0.02, 0}, wreck, keep));
}

TEST(ClaimPlanner, MakingWayGoesPastNoWreck) {
  const GroupInfo A = troop(1, {-1.2, 0.0}, {3.0, 0.0});
  const GroupInfo B = on_east_line();
  PlanInput in = input_of(B);
  in.wreck_keep = 0.147;
  const auto nearest = make_way_spot(in, B, {&A}, {}, cp());
  ASSERT_TRUE(nearest);
  // A robot of B lost half-way to that spot: another spot, whose way passes it wide.
  in.wrecks = {in.way.front() + 0.5 * (*nearest - in.way.front())};
  const auto other = make_way_spot(in, B, {&A}, {}, cp());
  ASSERT_TRUE(other);
  EXPECT_FALSE(other->isApprox(*nearest));
  EXPECT_TRUE(shift_clear_of_wrecks(in.centres, *other - in.way.front(), in.wrecks, 0.147));
}

TEST(ClaimPlanner, WhenNothingIsClearTheTroopStandsEvenInAHigherWay) {
  // The safety fallback: B stands on A's line, and every spot off it lies
  // behind B (it faces away from its target; a troop never backs through its
  // own formation).
  const GroupInfo A = troop(1, {-0.6, 0.0}, {3.0, 0.0});
  GroupInfo B = on_east_line();
  B.leader_pose.theta = M_PI / 2;
  const PlanInput in = input_of(B);
  EXPECT_FALSE(make_way_spot(in, B, {&A}, {}, cp()));
  const PlanChoice c = plan_below(in, B, {&A}, {}, -1, cp());
  EXPECT_EQ(c.option, PlanOption::wait);
  EXPECT_EQ(c.speed_cap, 0);
  EXPECT_EQ(c.against, 1u);
}

TEST(ClaimPlanner, StandingWhereAHigherTroopParksItMakesWayOutOfThereAtLeast) {
  // B stands on A's target, facing south to its own. Two more higher troops,
  // C and D, cross east just south of it: every spot B may shift to lies in
  // their ways, so none is clear of the whole ways. They can go round B on
  // their way; A cannot park where B stands: B makes way out of A's target
  // area, onto C's or D's way.
  const GroupInfo A = troop(1, {-1.0, 0.0}, {0.0, 0.0});
  const GroupInfo B = on_east_line();
  const GroupInfo C = troop(3, {-3.0, -0.3}, {3.0, -0.3});
  const GroupInfo D = troop(4, {-3.0, -0.8}, {3.0, -0.8});
  const std::vector<const GroupInfo*> above{&A, &C, &D};
  const PlanInput in = input_of(B);
  const Claim here = stopped_claim(in.centres, in.k, cp());
  ASSERT_TRUE(rests_in_way(here, in, B, {&A}, cp(), WayPart::target));
  ASSERT_FALSE(make_way_spot(in, B, above, {}, cp()));
  const PlanChoice c = plan_below(in, B, above, {}, -1, cp());
  EXPECT_EQ(c.option, PlanOption::make_way);
  EXPECT_EQ(c.against, 1u);
  std::vector<Vec2> there = in.centres;
  for (Vec2& x : there) x += c.spot - in.way.front();
  const Claim rest = stopped_claim(there, in.k, cp());
  EXPECT_FALSE(rests_in_way(rest, in, B, above, cp(), WayPart::target));
  EXPECT_TRUE(rests_in_way(rest, in, B, above, cp()));  // on C's or D's way, to be gone round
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
