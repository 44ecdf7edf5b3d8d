// Unit tests of core/method/risk: virtual circles and the anticipative
// congestion risk, the meeting angle, and the priority group (docs/method.md
// "Virtual circles and risk", "Priority").
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/angle.h"
#include "method/risk.h"

namespace shoal {
namespace {

/// A troop whose centroid is its leader's position, moving at v along theta,
/// with a hull of the given radius (hull postures left empty unless added).
GroupInfo troop(TroopId id, Vec2 centre, double theta, double v, double hull_radius = 0.3) {
  GroupInfo g;
  g.troop = id;
  g.leader_pose = {centre.x(), centre.y(), theta};
  g.leader_twist = {v, 0};
  g.centroid = centre;
  g.hull_radius = hull_radius;
  g.remaining_distance = 100;  // far from its target: it keeps moving over the horizon
  return g;
}

void set_hull(GroupInfo& g, const std::vector<Vec2>& pts) {
  g.hull.clear();
  RobotId id = 1;
  for (const Vec2& p : pts) g.hull.push_back({id++, {p.x(), p.y(), g.leader_pose.theta}});
}

VirtualCircle circle(Vec2 c, double r, Vec2 v) {
  VirtualCircle k;
  k.centre = c;
  k.radius = r;
  k.velocity = v;
  return k;
}

// ---------------------------------------------------------------- risk

TEST(Risk, VirtualCircleFromGroupInfo) {
  GroupInfo g = troop(1, {0.5, -0.2}, kPi / 3, 0.08, 0.17);
  g.leader_pose.x = 0.7;  // the centre is the centroid, not the leader
  const VirtualCircle c = virtual_circle(g, 0.30);
  EXPECT_EQ(c.centre, Vec2(0.5, -0.2));
  EXPECT_DOUBLE_EQ(c.radius, 0.47);
  EXPECT_NEAR(c.velocity.x(), 0.04, 1e-15);
  EXPECT_NEAR(c.velocity.y(), 0.08 * std::sin(kPi / 3), 1e-15);
}

TEST(Risk, ClosestApproachClosedForm) {
  const VirtualCircle a = circle({0, 0}, 0.5, {1, 0});
  const VirtualCircle b = circle({10, 2}, 0.5, {-1, 0});
  // d(t) = (10 - 2t, 2): smallest at t = 5, distance 2.
  Approach ap = closest_approach(a, b, 10);
  EXPECT_DOUBLE_EQ(ap.t, 5.0);
  EXPECT_DOUBLE_EQ(ap.distance, 2.0);
  // Clamped to the horizon.
  ap = closest_approach(a, b, 3);
  EXPECT_DOUBLE_EQ(ap.t, 3.0);
  EXPECT_DOUBLE_EQ(ap.distance, std::sqrt(20.0));
  // Moving apart: the closest approach is now.
  ap = closest_approach(b, circle({0, 0}, 0.5, {-3, 0}), 10);
  EXPECT_DOUBLE_EQ(ap.t, 0.0);
  EXPECT_DOUBLE_EQ(ap.distance, std::hypot(10.0, 2.0));
  // No relative velocity: constant distance, t = 0.
  ap = closest_approach(circle({0, 0}, 1, {0.1, 0.2}), circle({3, 4}, 1, {0.1, 0.2}), 10);
  EXPECT_DOUBLE_EQ(ap.t, 0.0);
  EXPECT_DOUBLE_EQ(ap.distance, 5.0);
  // A general case: t* = -d0.w / |w|^2.
  const VirtualCircle c = circle({1, 1}, 0, {0.3, -0.1});
  const VirtualCircle d = circle({4, -2}, 0, {-0.2, 0.4});
  const Vec2 d0(3, -3), w(-0.5, 0.5);
  const double ts = -d0.dot(w) / w.squaredNorm();
  ap = closest_approach(c, d, 100);
  EXPECT_NEAR(ap.t, ts, 1e-12);
  EXPECT_NEAR(ap.distance, (d0 + ts * w).norm(), 1e-12);
}

TEST(Risk, OverlapAndApproaching) {
  EXPECT_TRUE(circles_overlap(circle({0, 0}, 0.5, {0, 0}), circle({0.9, 0}, 0.5, {0, 0})));
  EXPECT_FALSE(circles_overlap(circle({0, 0}, 0.5, {0, 0}), circle({1.0, 0}, 0.5, {0, 0})));
  EXPECT_TRUE(approaching(circle({0, 0}, 0, {0.1, 0}), circle({2, 0}, 0, {0, 0})));
  EXPECT_FALSE(approaching(circle({0, 0}, 0, {-0.1, 0}), circle({2, 0}, 0, {0, 0})));
  // Crossing at right angles, still closing in.
  EXPECT_TRUE(approaching(circle({0, 0}, 0, {0.1, 0}), circle({2, -2}, 0, {0, 0.1})));
  // Same velocity: not approaching.
  EXPECT_FALSE(approaching(circle({0, 0}, 0, {0.1, 0}), circle({2, 0}, 0, {0.1, 0})));
}

TEST(Risk, HeadOnThreeMetresApartIsRaisedBeforeOverlapping) {
  const RiskParams p;
  const GroupInfo a = troop(1, {0, 0}, 0, 0.1);
  const GroupInfo b = troop(2, {3, 0}, kPi, 0.1);
  const VirtualCircle ca = virtual_circle(a, p.r_g), cb = virtual_circle(b, p.r_g);
  EXPECT_FALSE(circles_overlap(ca, cb));  // not now...
  const Approach ap = closest_approach(ca, cb, p.horizon);
  EXPECT_DOUBLE_EQ(ap.t, 10.0);  // they would meet at 15 s: clamped
  EXPECT_NEAR(ap.distance, 1.0, 1e-12);
  EXPECT_LT(ap.distance, ca.radius + cb.radius);  // ...but within the horizon
  EXPECT_TRUE(risk_raised(a, b, p));
  EXPECT_TRUE(risk_raised(b, a, p));
  EXPECT_FALSE(risk_cleared(a, b, p));
  // A shorter horizon does not see it yet.
  RiskParams shortp = p;
  shortp.horizon = 5;
  EXPECT_FALSE(risk_raised(a, b, shortp));
}

TEST(Risk, HeadOnMovingApartIsNotRaised) {
  const RiskParams p;
  const GroupInfo a = troop(1, {0, 0}, kPi, 0.1);
  const GroupInfo b = troop(2, {3, 0}, 0, 0.1);
  EXPECT_FALSE(risk_raised(a, b, p));
  EXPECT_TRUE(risk_cleared(a, b, p));
}

TEST(Risk, OverlappingButSeparatingIsNotRaised) {
  const RiskParams p;
  const GroupInfo a = troop(1, {0, 0}, kPi, 0.1);
  const GroupInfo b = troop(2, {0.8, 0}, 0, 0.1);
  EXPECT_TRUE(circles_overlap(virtual_circle(a, p.r_g), virtual_circle(b, p.r_g)));
  EXPECT_FALSE(risk_raised(a, b, p));
  // Cleared needs both: no overlap and a growing distance; still overlapping.
  EXPECT_FALSE(risk_cleared(a, b, p));
  // Once apart, it clears.
  const GroupInfo a2 = troop(1, {-0.3, 0}, kPi, 0.1);
  const GroupInfo b2 = troop(2, {1.0, 0}, 0, 0.1);
  EXPECT_TRUE(risk_cleared(a2, b2, p));
}

TEST(Risk, OverlappingAndApproachingIsRaised) {
  const RiskParams p;
  const GroupInfo a = troop(1, {0, 0}, 0, 0.1);
  const GroupInfo b = troop(2, {0.8, 0}, kPi, 0.05);
  EXPECT_TRUE(risk_raised(a, b, p));
  EXPECT_FALSE(risk_cleared(a, b, p));
}

TEST(Risk, ParallelTroopsFarApartAreNotRaised) {
  const RiskParams p;
  EXPECT_FALSE(risk_raised(troop(1, {0, 0}, 0, 0.1), troop(2, {0, 5}, 0, 0.1), p));
  // Converging slowly, but far beyond the circles within the horizon.
  EXPECT_FALSE(risk_raised(troop(1, {0, 0}, 0, 0.1), troop(2, {0, 5}, -0.05, 0.1), p));
  // Overtaking in the same lane is a risk.
  EXPECT_TRUE(risk_raised(troop(1, {0, 0}, 0, 0.1), troop(2, {1.5, 0}, 0, 0.02), p));
}

TEST(Risk, PriorityHasPassed) {
  const double clearance = 0.124;
  GroupInfo pt = troop(1, {1.1, 0}, 0, 0.1);        // P heads +x
  GroupInfo nt = troop(2, {0.65, 0.3}, kPi, 0.05);  // N heads -x
  // Before: P's rear (0.5) is behind N's front (0.8).
  set_hull(pt, {{0.5, 0.1}, {0.7, -0.1}, {0.6, 0.0}});
  set_hull(nt, {{0.6, 0.3}, {0.9, 0.4}, {0.8, 0.2}});
  EXPECT_FALSE(priority_has_passed(pt, nt, clearance));
  // After: P's rear 1.0 >= N's front 0.8 + clearance.
  set_hull(pt, {{1.0, 0.1}, {1.2, -0.1}, {1.1, 0.0}});
  set_hull(nt, {{0.6, 0.3}, {0.8, 0.4}, {0.7, 0.2}});
  EXPECT_TRUE(priority_has_passed(pt, nt, clearance));
  // Just short of the clearance.
  EXPECT_FALSE(priority_has_passed(pt, nt, 0.21));
  // P not moving: never passed.
  GroupInfo still = pt;
  still.leader_twist.v = 0;
  EXPECT_FALSE(priority_has_passed(still, nt, clearance));
  // Along P's velocity, whatever the world axes: P heading -y.
  GroupInfo p2 = troop(1, {0, -1}, -kPi / 2, 0.1);
  GroupInfo n2 = troop(2, {0.2, 0}, kPi / 2, 0.1);
  set_hull(p2, {{0, -1}, {0.1, -1.2}});
  set_hull(n2, {{0.2, 0}, {0.3, -0.1}});
  EXPECT_TRUE(priority_has_passed(p2, n2, clearance));
  n2.leader_pose.theta = -kPi / 2;  // N now heads the same way, level with P's rear
  set_hull(n2, {{0.2, -0.95}, {0.3, -1.1}});
  EXPECT_FALSE(priority_has_passed(p2, n2, clearance));
}

TEST(Risk, PriorityHasPassedUsesTheLeaderWhenTheHullIsEmpty) {
  GroupInfo pt = troop(1, {1.0, 0}, 0, 0.1);
  GroupInfo nt = troop(2, {0.5, 0}, kPi, 0.1);
  EXPECT_TRUE(priority_has_passed(pt, nt, 0.124));
  nt.leader_pose.x = 0.9;
  EXPECT_FALSE(priority_has_passed(pt, nt, 0.124));
}

TEST(Risk, MeetingAngle) {
  EXPECT_DOUBLE_EQ(meeting_angle(troop(1, {0, 0}, 0, 0.1), troop(2, {3, 0}, kPi, 0.1)), kPi);
  EXPECT_DOUBLE_EQ(meeting_angle(troop(1, {0, 0}, 0.4, 0.1), troop(2, {3, 0}, 0.4, 0.1)), 0.0);
  EXPECT_NEAR(meeting_angle(troop(1, {0, 0}, 0.3, 0.1), troop(2, {3, 0}, 0.3 + 5 * kPi / 4, 0.1)),
              5 * kPi / 4, 1e-12);
  // Wrapped into [0, 2 pi), both ways round.
  EXPECT_NEAR(meeting_angle(troop(1, {0, 0}, kPi / 2, 0.1), troop(2, {3, 0}, -kPi / 4, 0.1)),
              5 * kPi / 4, 1e-12);
  EXPECT_NEAR(meeting_angle(troop(1, {0, 0}, -kPi / 4, 0.1), troop(2, {3, 0}, kPi / 2, 0.1)),
              3 * kPi / 4, 1e-12);
}

// ---------------------------------------------------------------- priority

GroupInfo scored(TroopId id, double speed, double remaining, double initial, double energy,
                 std::uint32_t size) {
  GroupInfo g;
  g.troop = id;
  g.cruise_speed = speed;
  g.remaining_distance = remaining;
  g.initial_distance = initial;
  g.energy = energy;
  g.size = size;
  return g;
}

TEST(Priority, ScoreValues) {
  const PriorityWeights w;
  // 0.05 / 0.1 + 2 / 4 + 3 / (3 * 10) = 0.5 + 0.5 + 0.1, weighted 1/3 each.
  EXPECT_NEAR(priority_score(scored(1, 0.05, 2, 4, 3, 3), 0.1, 10, w), 1.1 / 3, 1e-12);
  const PriorityWeights custom{0.5, 0.25, 0.25};
  EXPECT_NEAR(priority_score(scored(1, 0.05, 2, 4, 3, 3), 0.1, 10, custom),
              0.5 * 0.5 + 0.25 * 0.5 + 0.25 * 0.1, 1e-12);
}

TEST(Priority, ScoreGuardsDivisions) {
  const PriorityWeights w;
  // No initial distance: the distance term is 0.
  EXPECT_NEAR(priority_score(scored(1, 0.05, 2, 0, 3, 3), 0.1, 10, w), 0.6 / 3, 1e-12);
  // No robots: the energy term is 0.
  EXPECT_NEAR(priority_score(scored(1, 0.05, 2, 4, 3, 0), 0.1, 10, w), 1.0 / 3, 1e-12);
  // Nothing meaningful at all: 0, finite.
  EXPECT_EQ(priority_score(scored(1, 0.05, 2, 0, 3, 0), 0, 0, w), 0.0);
}

TEST(Priority, LargerScoreWinsTiesToLowerId) {
  const PriorityWeights w;
  const GroupInfo a = scored(7, 0.05, 2, 4, 3, 3);
  const GroupInfo b = scored(3, 0.05, 2, 4, 3, 3);
  EXPECT_EQ(priority_troop(a, b, 0.1, 10, w), 3u);
  EXPECT_EQ(priority_troop(b, a, 0.1, 10, w), 3u);
  const GroupInfo faster = scored(7, 0.08, 2, 4, 3, 3);
  EXPECT_EQ(priority_troop(faster, b, 0.1, 10, w), 7u);
  EXPECT_EQ(priority_troop(b, faster, 0.1, 10, w), 7u);
}

TEST(Priority, MoreRemainingDistanceGetsPriority) {
  const PriorityWeights w;
  // Same everything but the fraction of the route still ahead.
  const GroupInfo farther = scored(5, 0.05, 3.0, 4, 3, 3);
  const GroupInfo closer = scored(2, 0.05, 1.0, 4, 3, 3);
  EXPECT_GT(priority_score(farther, 0.1, 10, w), priority_score(closer, 0.1, 10, w));
  EXPECT_EQ(priority_troop(farther, closer, 0.1, 10, w), 5u);
  EXPECT_EQ(priority_troop(closer, farther, 0.1, 10, w), 5u);
  // It is the fraction that counts, not the metres.
  const GroupInfo long_route = scored(5, 0.05, 3.0, 12, 3, 3);  // 25 % left
  const GroupInfo short_route = scored(2, 0.05, 1.0, 2, 3, 3);  // 50 % left
  EXPECT_EQ(priority_troop(long_route, short_route, 0.1, 10, w), 2u);
}

TEST(Risk, ATroopThatStopsAtItsTargetShortOfTheOtherRaisesNothing) {
  RiskParams p;
  // b stands still 1.2 m ahead of a; a stops after 0.3 m, at its target.
  GroupInfo a = troop(1, {0, 0}, 0, 0.1, 0.15);
  a.remaining_distance = 0.3;
  const GroupInfo b = troop(2, {1.2, 0}, 0, 0.0, 0.15);
  EXPECT_FALSE(risk_raised(a, b, p));
  // Driving on, it would run into b.
  a.remaining_distance = 2.0;
  EXPECT_TRUE(risk_raised(a, b, p));
}

TEST(Risk, ClosestApproachWithStopsMatchesPiecewiseMotion) {
  // a moves +x at 1 m/s for 1 s then stops; b stands at (3, 0): closest at t = 1, d = 2.
  const VirtualCircle a{{0, 0}, 0.1, {1, 0}}, b{{3, 0}, 0.1, {0, 0}};
  const Approach c = closest_approach_with_stops(a, 1.0, b, 0.0, 10.0);
  EXPECT_NEAR(c.t, 1.0, 1e-12);
  EXPECT_NEAR(c.distance, 2.0, 1e-12);
  // Without the stop it would reach b at t = 3.
  EXPECT_NEAR(closest_approach(a, b, 10.0).distance, 0.0, 1e-12);
}

}  // namespace

TEST(Risk, AsResumedHeadsForTheTargetAtCruiseSpeed) {
  GroupInfo g = troop(2, {1.0, 1.0}, 0.3, 0.0);
  g.cruise_speed = 0.07;
  g.target = {1.0, 3.0};
  const GroupInfo r = as_resumed(g);
  EXPECT_NEAR(r.leader_pose.theta, kPi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(r.leader_twist.v, 0.07);
  EXPECT_DOUBLE_EQ(r.remaining_distance, 2.0);
  EXPECT_EQ(r.centroid, g.centroid);
  // An arrived troop stays as it is.
  g.mode = TroopMode::arrived;
  EXPECT_DOUBLE_EQ(as_resumed(g).leader_twist.v, 0.0);
  EXPECT_DOUBLE_EQ(as_resumed(g).leader_pose.theta, 0.3);
}

TEST(Risk, AHaltedTroopIsNotClearedWhileResumingWouldMeetPAgain) {
  // P heads east; N waits north of P's line, its target south of it.
  const RiskParams rp;
  GroupInfo p = troop(1, {0.0, 0.0}, 0.0, 0.1, 0.1);
  GroupInfo n = troop(2, {0.3, 0.6}, -kPi / 2, 0.0, 0.1);
  n.cruise_speed = 0.1;
  n.target = {0.3, -1.5};
  p.remaining_distance = 1.5;
  // Halted, N is no risk (P drives past), but moving on it would cut across P.
  EXPECT_FALSE(risk_raised(p, n, rp));
  EXPECT_TRUE(risk_raised(p, as_resumed(n), rp));
  // Once P is well past N's line, moving on raises nothing.
  p.centroid = {1.6, 0.0};
  p.leader_pose = {1.65, 0.0, 0.0};
  EXPECT_FALSE(risk_raised(p, as_resumed(n), rp));
}

}  // namespace shoal
