// Unit tests of core/method/commitment: the region a robot can reach, the
// commit order, one tick of the rule, and the two promises it keeps in a
// closed loop of robots driven at each other (docs/method.md "Commitment").
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/drive.h"
#include "control/unicycle.h"
#include "method/commitment.h"

namespace shoal {
namespace {

const DriveLimits kDrive;  // e-puck: r 0.037, b 0.0265, 0.129 m/s
const double kDt = 0.05;

ReachParams params() {
  ReachParams p;
  p.dt = kDt;
  p.v_max = kDrive.v_max;
  p.half_axle = kDrive.half_axle;
  p.inflate = kDrive.body_radius;
  return p;
}

// A command as a robot's controller may give it: any twist, saturated.
Twist any_command(std::mt19937& rng) {
  std::uniform_real_distribution<double> v(-0.05, 0.2), w(-8, 8);
  return saturate({v(rng), w(rng)}, kDrive);
}

// How far a robot at full speed gets in n ticks.
double ticks(int n) {
  return n * kDrive.v_max * kDt;
}

GroupInfo sample(TroopId t, Tick k, Claim commit, Claim intent, std::uint32_t rank = 0,
                 double intent_speed = kDrive.v_max) {
  GroupInfo g;
  g.intent_speed = intent_speed;
  g.troop = t;
  g.tick = k;
  g.plan_rank = rank;
  g.commit = std::move(commit);
  g.intent = std::move(intent);
  return g;
}

// How deep p lies inside the convex region r: its least distance to an edge
// line (negative outside).
double depth(const Region& r, const Vec2& p) {
  double d = INFINITY;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Vec2 a = r[i], e = r[(i + 1) % r.size()] - a;
    d = std::min(d, (e.x() * (p - a).y() - e.y() * (p - a).x()) / e.norm());
  }
  return d;
}

Claim at_rest(const Vec2& where, Tick from = 1) {
  return reach_claim({Pose2{where.x(), where.y(), 0}}, {0.0}, from, params());
}

TEST(Commitment, TheReachRegionHoldsEveryPathARobotCanDriveWithItsMarginAround) {
  std::mt19937 rng(7);
  const ReachParams p = params();
  for (int trial = 0; trial < 300; ++trial) {
    const Pose2 start{0.3, -0.2, std::uniform_real_distribution<double>(-M_PI, M_PI)(rng)};
    const int n = 1 + trial % 3;
    const Region r = reach_region(start, ticks(n), p);
    ASSERT_TRUE(is_convex_region(r));
    Pose2 at = start;
    for (int i = 0; i < n; ++i) {
      at = integrate_unicycle(at, any_command(rng), kDt);
      // The centre, with a body radius round it, inside.
      EXPECT_GE(depth(r, at.position()), p.inflate - 1e-12) << trial << " " << i;
    }
  }
}

TEST(Commitment, TheTightestTurnsAndTheStraightLineEndInTheBox) {
  // Full speed at the tightest turn either way, and straight on: the paths
  // that reach the box's side and its front.
  const ReachParams p = params();
  const double reach = ticks(3);
  const double side = p.half_axle * (1 - std::cos(reach / p.half_axle));
  for (const double w : {kDrive.v_max / kDrive.half_axle, -kDrive.v_max / kDrive.half_axle, 0.0}) {
    Pose2 at{0, 0, 0};
    for (int i = 0; i < 3; ++i) at = integrate_unicycle(at, {kDrive.v_max, w}, kDt);
    EXPECT_GE(at.x, 0);
    EXPECT_LE(at.x, reach + 1e-15);
    EXPECT_LE(std::abs(at.y), side + 1e-15);
    if (w != 0) {
      EXPECT_NEAR(std::abs(at.y), side, 1e-12);  // the box is tight there
    } else {
      EXPECT_NEAR(at.x, reach, 1e-15);
    }
  }
}

TEST(Commitment, TheStepIsTheSlowerOfTheSpeedAndWheelLimits) {
  Scenario s;
  s.dt = 0.1;
  s.drive.v_max = 0.2;
  s.drive.wheel_speed_max = 0.15;
  const ReachParams p = reach_params(s);
  EXPECT_DOUBLE_EQ(p.v_max, 0.15);
  EXPECT_DOUBLE_EQ(p.dt, 0.1);
  EXPECT_DOUBLE_EQ(p.half_axle, s.drive.half_axle);
  EXPECT_DOUBLE_EQ(p.inflate, s.drive.body_radius);
}

TEST(Commitment, AReachIsNarrowerThanItIsLongAndNothingBehindTheRobot) {
  const ReachParams p = params();
  const Region r = reach_region({0, 0, 0}, ticks(3), p);
  const double reach = ticks(3);
  // Ahead it holds the full reach; sideways the tightest turn's drift only.
  EXPECT_TRUE(region_contains(r, {reach + p.inflate - 1e-9, 0}));
  const double side = p.half_axle * (1 - std::cos(reach / p.half_axle));
  EXPECT_LT(side, reach / 2);
  EXPECT_FALSE(region_contains(r, {reach / 2, side + p.inflate + 1e-3}));
  EXPECT_FALSE(region_contains(r, {-p.inflate - 1e-3, 0}));
  // A robot driving away from a standing one 2 r + 1 mm behind it asks for
  // nothing of that one's space; driving at it, it does.
  const Claim standing = at_rest({-2 * p.inflate - 0.001, 0});
  EXPECT_FALSE(claims_conflict(reach_claim({Pose2{0, 0, 0}}, {ticks(3)}, 1, p), standing));
  EXPECT_TRUE(claims_conflict(reach_claim({Pose2{0, 0, M_PI}}, {ticks(3)}, 1, p), standing));
}

TEST(Commitment, AClaimWithinAnotherIsInsideItInSpaceAndTime) {
  const ReachParams p = params();
  const Claim wide = reach_claim({Pose2{0, 0, 0}}, {ticks(3)}, 5, p);
  EXPECT_TRUE(claim_within(reach_claim({Pose2{0.01, 0, 0}}, {ticks(0)}, 6, p), wide));
  EXPECT_FALSE(claim_within(reach_claim({Pose2{0.01, 0, 0}}, {ticks(0)}, 4, p), wide));   // earlier
  EXPECT_FALSE(claim_within(reach_claim({Pose2{-0.01, 0, 0}}, {ticks(0)}, 6, p), wide));  // behind
}

TEST(Commitment, PastTwentyFourRobotsNeighboursShareAnEntry) {
  const ReachParams p = params();
  std::vector<Pose2> poses;
  for (int i = 0; i < 30; ++i) poses.push_back({0.2 * i, 0, 0});
  const Claim c = reach_claim(poses, std::vector<double>(30, ticks(2)), 3, p);
  EXPECT_EQ(c.entries.size(), 15u);  // two to an entry
  for (const Pose2& q : poses) EXPECT_TRUE(claim_holds(c, 3, q.position()));
  EXPECT_EQ(c.entries.front().to, kForever);
  EXPECT_FALSE(claim_holds(c, 2, poses.front().position()));  // not before `from`
}

TEST(Commitment, IntentsAreCommittedInOrderAndNeverIntoAnotherTroopsClaim) {
  const ReachParams p = params();
  // Troops 1 and 2 both ask for the same space; 2 is ranked first.
  const Claim ask = reach_claim({Pose2{0, 0, 0}}, {ticks(3)}, 1, p);
  const GroupInfo a = sample(1, 0, at_rest({-0.2, 0}), ask, 2);
  const GroupInfo b = sample(2, 0, at_rest({0.2, 0}), ask, 1);
  EXPECT_TRUE(commits_before(b, a));
  EXPECT_EQ(committed_intents({&a, &b}), std::vector<TroopId>{2});
  // Ranked first, 2 still cannot ask for space 1 has committed.
  const GroupInfo a_there = sample(1, 0, ask, at_rest({-0.2, 0}), 2);
  EXPECT_EQ(committed_intents({&a_there, &b}), std::vector<TroopId>{1});
  // Apart, both go; out of a cluster, by troop id after the ranked ones.
  const GroupInfo c =
      sample(3, 0, at_rest({1, 1}), reach_claim({Pose2{1, 1, 0}}, {ticks(3)}, 1, p));
  EXPECT_TRUE(commits_before(a, c));
  EXPECT_EQ(committed_intents({&c, &b}), (std::vector<TroopId>{2, 3}));
  // Only an intent that is committed bars the ones after it. 2's intent
  // meets 1's and 4's, but 4 stands where 2 would go: 2 is refused, so 1 goes.
  const GroupInfo a2 =
      sample(1, 0, at_rest({-0.2, 0}), reach_claim({Pose2{0, 0, 0}}, {ticks(3)}, 1, p), 2);
  const GroupInfo b2 =
      sample(2, 0, at_rest({0.4, 0.3}), reach_claim({Pose2{0.03, 0, 0}}, {ticks(3)}, 1, p), 1);
  const GroupInfo d = sample(4, 0, at_rest({0.12, 0}), at_rest({0.12, 0}), 3);
  ASSERT_TRUE(claims_conflict(a2.intent, b2.intent));
  ASSERT_TRUE(claims_conflict(b2.intent, d.commit));
  ASSERT_FALSE(claims_conflict(a2.intent, d.commit));
  EXPECT_EQ(committed_intents({&a2, &b2, &d}), (std::vector<TroopId>{1, 4}));
  EXPECT_TRUE(intent_committed({&a2, &b2, &d}, 0));
  EXPECT_FALSE(intent_committed({&a2, &b2, &d}, 1));
}

TEST(Commitment, ATroopHeldKeepsWhereItComesToRestWithinItsClaim) {
  const ReachParams p = params();
  CommitInput in{5, {Pose2{0, 0, 0}}, kDrive.v_max, {false}};
  const GroupInfo own = sample(1, 4, reach_claim({Pose2{-0.01, 0, 0}}, {ticks(3)}, 4, p),
                               reach_claim({Pose2{-0.01, 0, 0}}, {ticks(3)}, 5, p));
  // Another troop's committed claim in the way: held, at rest where it stops.
  const std::vector<GroupInfo> others{sample(2, 4, at_rest({0.08, 0}), Claim{})};
  const Commitment held = commit_tick(in, &own, others, p);
  EXPECT_TRUE(held.hold);
  EXPECT_EQ(held.commit, reach_claim(in.poses, {ticks(1)}, 6, p));
  EXPECT_TRUE(claim_within(held.commit, own.commit));
  // Its robots still move at 5; standing next, it asks for nothing more,
  // as no slower rung clears the other troop.
  EXPECT_EQ(held.intent, reach_claim(in.poses, {ticks(1)}, 6, p));
  EXPECT_EQ(held.intent_speed, 0);
  EXPECT_EQ(held.speed, 0);
  // Nothing in the way: its intent of tick 4 is its claim, and it moves on.
  const Commitment goes = commit_tick(in, &own, {}, p);
  EXPECT_FALSE(goes.hold);
  EXPECT_EQ(goes.commit, own.intent);
  EXPECT_EQ(goes.intent, reach_claim(in.poses, {ticks(3)}, 6, p));
  EXPECT_EQ(goes.speed, own.intent_speed);
  EXPECT_EQ(goes.intent_speed, kDrive.v_max);
  // A sample older than k - 1 commits nothing; a rest outside the old claim
  // (here: behind it) is not taken, the old claim is kept.
  GroupInfo stale = own;
  stale.tick = 3;
  EXPECT_TRUE(commit_tick(in, &stale, {}, p).hold);
  CommitInput behind{5, {Pose2{-0.05, 0, 0}}, 0, {false}};
  EXPECT_EQ(commit_tick(behind, &stale, {}, p).commit, own.commit);
  // A new leader with no sample to go on from (its predecessor fell
  // silent) stands where its robots come to rest.
  const Commitment orphan = commit_tick(in, nullptr, {}, p);
  EXPECT_TRUE(orphan.hold);
  EXPECT_EQ(orphan.speed, 0);
  EXPECT_EQ(orphan.commit, reach_claim(in.poses, {ticks(1)}, 6, p));
}

TEST(Commitment, ATroopNearAnotherAsksToDriveOnlyAsFastAsClearsIt) {
  const ReachParams p = params();
  const CommitInput in{5, {Pose2{0, 0, 0}}, kDrive.v_max, {false}};
  const GroupInfo own = sample(1, 4, reach_claim({Pose2{-0.01, 0, 0}}, {ticks(3)}, 4, p),
                               reach_claim({Pose2{0, 0, 0}}, {ticks(2)}, 5, p));
  // A standing robot 2 mm past where two more ticks at full speed end: a
  // third at v_max or v_max / 2 would meet it, at v_max / 4 it does not.
  const double x = 2 * p.inflate + ticks(2) + 0.002;
  const std::vector<GroupInfo> others{sample(2, 4, at_rest({x, 0}), Claim{})};
  const Commitment c = commit_tick(in, &own, others, p);
  EXPECT_FALSE(c.hold);
  EXPECT_EQ(c.intent_speed, kDrive.v_max / 4);
  EXPECT_EQ(c.intent, reach_claim(in.poses, {ticks(2) + kDrive.v_max / 4 * kDt}, 6, p));
  EXPECT_FALSE(claims_conflict(c.intent, others[0].commit));
}

TEST(Commitment, AnArrivedRobotClaimsWhereItStandsAndAFirstTickIsTakenOnTrust) {
  const ReachParams p = params();
  const CommitInput in{0, {Pose2{0, 0, 0}, Pose2{1, 0, 0}}, kDrive.v_max, {false, true}};
  const Commitment first = commit_tick(in, nullptr, {}, p);
  EXPECT_FALSE(first.hold);
  // Ticks 0 and 1 go uncommitted: two ticks of reach, none for the arrived robot.
  EXPECT_EQ(first.commit, reach_claim(in.poses, {ticks(2), 0}, 1, p));
  EXPECT_EQ(first.intent, reach_claim(in.poses, {ticks(3), 0}, 1, p));
  EXPECT_EQ(first.speed, kDrive.v_max);
}

// Robots of troops of one, driven at a common point with any commands their
// controllers may give, each tick as a leader runs it: the command at k obeys
// the decision of k - 1, the rule runs on the samples of k - 1. Both promises
// hold at every tick, and no two robots ever touch.
TEST(Commitment, InAClosedLoopEveryCentreStaysInItsClaimAndNoTwoClaimsMeet) {
  const ReachParams p = params();
  std::mt19937 rng(11);
  const int n = 6;
  std::vector<Pose2> pose;
  for (int i = 0; i < n; ++i) {
    const double a = i * 2 * M_PI / n;
    pose.push_back({0.25 * std::cos(a), 0.25 * std::sin(a), a + M_PI});
  }
  std::vector<GroupInfo> prev(n);
  std::vector<double> speed(n, kDrive.v_max);  // as each troop's last decision allows
  std::uint64_t holds = 0, slowed = 0;
  for (Tick k = 0; k < 400; ++k) {
    std::vector<GroupInfo> now(n);
    std::vector<Pose2> next(n);
    for (int i = 0; i < n; ++i) {
      // Towards the middle, turning at random, no faster than committed.
      const Vec2 to_mid = -pose[i].position();
      const double bearing = std::atan2(to_mid.y(), to_mid.x()) - pose[i].theta;
      DriveLimits limits = kDrive;
      limits.v_max = speed[i];
      const Twist u =
          speed[i] == 0
              ? Twist{}
              : saturate({0.12, 4 * std::sin(bearing) + std::normal_distribution<>(0, 3)(rng)},
                         limits);
      next[i] = integrate_unicycle(pose[i], u, kDt);
      std::vector<GroupInfo> others;
      for (int j = 0; j < n; ++j)
        if (j != i && k > 0) others.push_back(prev[j]);
      CommitInput in;
      in.k = k;
      in.poses = {pose[i]};
      in.speed = speed[i];
      in.arrived = {false};
      const Commitment c = commit_tick(in, k > 0 ? &prev[i] : nullptr, others, p);
      now[i] = sample(static_cast<TroopId>(i + 1), k, c.commit, c.intent,
                      static_cast<std::uint32_t>(1 + (i * 5 + k / 50) % n), c.intent_speed);
      speed[i] = c.speed;
      holds += c.hold;
      slowed += c.speed > 0 && c.speed < kDrive.v_max;
    }
    for (int i = 0; i < n; ++i) {
      ASSERT_TRUE(claim_holds(now[i].commit, k + 1, next[i].position())) << "tick " << k;
      for (int j = i + 1; j < n; ++j) {
        ASSERT_FALSE(claims_conflict(now[i].commit, now[j].commit)) << "tick " << k;
        ASSERT_GT((next[i].position() - next[j].position()).norm(), 2 * kDrive.body_radius);
      }
    }
    pose = next;
    prev = now;
  }
  EXPECT_GT(holds, 10u);             // they met: the rule had work to do
  EXPECT_GT(slowed, 10u) << slowed;  // and some squeezed by slower
}

}  // namespace
}  // namespace shoal
