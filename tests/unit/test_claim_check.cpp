// Unit tests of core/world/claim_check: the two promises of the committed
// claims, judged tick by tick whatever order the samples come in, and how
// well the nominal claims foretold the troops.
#include <gtest/gtest.h>

#include "world/claim_check.h"

namespace shoal {
namespace {

Region square(double x0, double y0, double side) {
  return {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
}

// A troop whose nominal and committed claims are the same.
GroupInfo claim_of(TroopId t, Tick k, Region r) {
  GroupInfo g;
  g.troop = t;
  g.tick = k;
  g.claim.entries.push_back({k, k + 100, std::move(r)});
  g.commit = g.claim;
  return g;
}

RobotState robot(RobotId id, TroopId t, double x, double y) {
  RobotState s;
  s.id = id;
  s.troop = t;
  s.pose = {x, y, 0};
  return s;
}

TEST(ClaimCheck, ARobotOutsideItsTroopsClaimOfTheTickBeforeIsCounted) {
  ClaimCheck c(200, 0);
  c.record(0, {robot(101, 1, 0.5, 0.5), robot(201, 2, 5.5, 0.5)});
  c.observe(claim_of(1, 0, square(0, 0, 1)));
  c.observe(claim_of(2, 0, square(5, 0, 1)));
  c.record(1, {robot(101, 1, 1.25, 0.5), robot(201, 2, 5.5, 0.5)});  // 101 strayed 0.25 m
  c.finish();
  EXPECT_EQ(c.judged(), 2u);
  EXPECT_EQ(c.outside(), 1u);
  EXPECT_NEAR(c.max_outside(), 0.25, 1e-12);
  EXPECT_EQ(c.conflicts(), 0u);
}

TEST(ClaimCheck, TwoTroopsWhoseClaimsOfOneTickIntersectAreAConflict) {
  ClaimCheck c(200, 0);
  c.record(0, {robot(101, 1, 0.5, 0.5), robot(201, 2, 1.5, 0.5)});
  // Samples in any order: troop 2's before troop 1's.
  c.observe(claim_of(2, 0, square(0.9, 0, 1)));
  c.observe(claim_of(1, 0, square(0, 0, 1)));
  c.record(1, {robot(101, 1, 0.5, 0.5), robot(201, 2, 1.5, 0.5)});
  c.finish();
  EXPECT_EQ(c.conflicts(), 1u);
  EXPECT_EQ(c.outside(), 0u);
  // claims.csv holds each entry that holds tick 1.
  const std::string text = c.text();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
  EXPECT_EQ(c.lines(), 2u);
}

TEST(ClaimCheck, NominalClaimsThatMeetBreakNoPromise) {
  ClaimCheck c(200, 0);
  c.record(0, {robot(101, 1, 0.5, 0.5), robot(201, 2, 1.5, 0.5)});
  GroupInfo a = claim_of(1, 0, square(0, 0, 1)), b = claim_of(2, 0, square(1.2, 0, 1));
  a.claim.entries.front().region = square(0, 0, 1.5);  // where 1 means to go reaches 2
  c.observe(a);
  c.observe(b);
  c.record(1, {robot(101, 1, 0.5, 0.5), robot(201, 2, 1.5, 0.5)});
  c.finish();
  EXPECT_EQ(c.nominal_conflicts(), 1u);
  EXPECT_EQ(c.conflicts(), 0u);  // what they committed to is apart
  EXPECT_EQ(c.outside(), 0u);
  EXPECT_EQ(c.summary()["nominal_conflicts"], 1);
}

TEST(ClaimCheck, ACentreIsJudgedAgainstTheCommittedClaimNotTheNominalOne) {
  ClaimCheck c(200, 0);
  c.record(0, {robot(101, 1, 0.5, 0.5)});
  GroupInfo a = claim_of(1, 0, square(0, 0, 1));
  a.commit.entries.front().region = square(0, 0, 0.25);  // committed to less than it means
  c.observe(a);
  c.record(1, {robot(101, 1, 0.5, 0.5)});
  c.finish();
  EXPECT_EQ(c.outside(), 1u);
  EXPECT_NEAR(c.max_outside(), 0.25, 1e-12);
}

TEST(ClaimCheck, ATickIsJudgedOnceItsPositionsAreInAndLateClaimsAreSetApart) {
  ClaimCheck c(200, 20);
  for (Tick k = 0; k <= 40; ++k) {
    c.record(k, {robot(101, 1, 0.5, 0.5)});
    c.observe(claim_of(1, k, square(0, 0, 1)));
  }
  EXPECT_GE(c.judged(), 15u);                  // the older ticks are judged as the run goes
  c.observe(claim_of(1, 2, square(0, 0, 1)));  // a tick judged already
  c.finish();
  // Ticks 0..20 are judged; the last 20 never are, whether their claims are in
  // or not, so that a report does not hang on the last samples' timing.
  EXPECT_EQ(c.judged(), 21u);
  EXPECT_EQ(c.summary()["late"], 1);
  EXPECT_EQ(c.outside(), 0u);
}

TEST(ClaimCheck, AClaimIsHeldToItsWholeHorizonNotOnlyTheNextTick) {
  ClaimCheck c(10, 0);
  // Troop 1 claims the unit square for ticks [0, 100) at tick 0 only, then
  // drifts out of it by 0.1 m a tick from tick 3 on; later claims follow it.
  for (Tick k = 0; k <= 12; ++k) {
    const double x = k < 3 ? 0.5 : 0.5 + 0.1 * static_cast<double>(k - 2);
    c.record(k, {robot(101, 1, x, 0.5)});
    if (k == 0)
      c.observe(claim_of(1, 0, square(0, 0, 1)));
    else
      c.observe(claim_of(1, k, square(x - 0.05, 0.4, 0.2)));
  }
  c.finish();
  EXPECT_EQ(c.outside(), 0u);  // every next tick was inside the claim before it
  // Followed over the horizon: the claims of every tenth tick. Tick 0's is
  // broken at ticks 8 (x = 1.1), 9 and 10, the end of its horizon; tick 10's
  // (x up to 1.35) at 12 (x = 1.5).
  EXPECT_EQ(c.horizon_outside(), 4u);
  EXPECT_NEAR(c.horizon_max_outside(), 0.3, 1e-9);  // tick 0's claim at tick 10 (x = 1.3)
}

TEST(ClaimCheck, ALostRobotIsNotHeldToItsTroopsClaim) {
  ClaimCheck c(200, 0);
  c.record(0, {robot(101, 1, 0.5, 0.5)});
  c.observe(claim_of(1, 0, square(0, 0, 1)));
  RobotState lost = robot(101, 1, 3, 3);
  lost.lost = true;
  c.record(1, {lost});
  c.finish();
  EXPECT_EQ(c.outside(), 0u);
}

}  // namespace
}  // namespace shoal
