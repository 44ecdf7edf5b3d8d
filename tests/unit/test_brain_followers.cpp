// Unit tests of TroopBrain's parts on their own (core/method/motion): a
// follower going round what stands or comes across its way, and a leader
// waiting for followers that turned back with it: no TroopBrain, no World.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "brain_samples.h"
#include "control/drive.h"
#include "control/sbc.h"
#include "control/unicycle.h"
#include "formation/formation.h"
#include "geometry/clear_path.h"
#include "geometry/polyline.h"
#include "method/motion.h"
#include "method/pair_decision.h"
#include "method/reunion.h"
#include "method/strategy.h"
#include "method/troop_brain.h"
#include "method/troop_claim.h"
#include "shipped_scenario.h"
#include "troop_samples.h"

namespace shoal {
namespace {

using test::at_start;
using test::head_on;

struct FollowerRun {
  double closest = 1e9;
  double left = 0;  ///< m from its slot at the end
};
FollowerRun follow_to_slot(const Scenario& s, const TroopSpec& t, const LocalInfo& plan,
                           const Vec2& standing) {
  std::vector<RobotState> troop = at_start(s, t);
  const Pose2 slot = troop[1].pose;
  const Vec2 back(-std::cos(slot.theta), -std::sin(slot.theta));
  troop[1].pose = {slot.x + 0.5 * back.x(), slot.y + 0.5 * back.y(), slot.theta};
  Observation obs;
  obs.troop = troop;
  TroopMotion motion(s, t, 1);
  FollowerRun out;
  for (int k = 0; k < 1200; ++k) {
    const Twist u = saturate(motion.execute(obs, 0, plan), s.drive);
    obs.troop[1].pose = integrate_unicycle(obs.troop[1].pose, u, s.dt);
    out.closest = std::min(out.closest, (obs.troop[1].pose.position() - standing).norm());
  }
  out.left = (obs.troop[1].pose.position() - slot.position()).norm();
  return out;
}

// A follower off its slot whose straight way back passes a robot of another
// troop that stands (LocalInfo::standing) goes round it, near standing_keep
// off and at least the 2 r + 2 cm robots of two troops keep, and on to its
// slot; told nothing, it passes far closer.
TEST(BrainParts, AFollowerOffItsSlotGoesRoundAStandingRobotOnItsWay) {
  const Scenario s = head_on();
  const TroopSpec& t = s.troops.front();
  const Pose2 slot = at_start(s, t)[1].pose;
  const Vec2 mid = slot.position() - 0.25 * Vec2(std::cos(slot.theta), std::sin(slot.theta));
  LocalInfo plan;
  plan.standing = {mid};
  const FollowerRun round = follow_to_slot(s, t, plan, mid);
  EXPECT_GE(round.closest, 2 * s.drive.body_radius + 0.02);
  EXPECT_LT(round.left, 0.05);
  const FollowerRun blind = follow_to_slot(s, t, LocalInfo{}, mid);
  EXPECT_LT(blind.closest, 2 * s.drive.body_radius + 0.01);
}

// A follower already within standing_keep of a robot that stands on its
// right, its slot behind it on the far side of its way: it turns round on
// its tightest forward arc, and turning right (the shorter way round to its
// aim) that arc would take it into the standing robot (eight-random seed 32
// at 12 troops: from 0.103 m to 0.081 m). It turns left, away from it, and
// keeps at least the 2 r + 2 cm robots of two troops keep.
TEST(BrainParts, AFollowerTurningRoundBesideAStandingRobotTurnsAwayFromIt) {
  const Scenario s = head_on();
  const TroopSpec& t = s.troops.front();
  std::vector<RobotState> troop = at_start(s, t);
  const Vec2 slot = troop[1].pose.position();
  const double th = 0.5;
  const auto dir = [](double a) { return Vec2(std::cos(a), std::sin(a)); };
  const double deg = M_PI / 180;
  const Vec2 from = slot - 0.3 * dir(th - 169 * deg);
  const Vec2 standing = from + 0.103 * dir(th - 85 * deg);
  troop[1].pose = {from.x(), from.y(), th};
  Observation obs;
  obs.troop = troop;
  LocalInfo plan;
  plan.standing = {standing};
  TroopMotion motion(s, t, 1);
  double closest = 1e9;
  for (int k = 0; k < 1200; ++k) {
    const Twist u = saturate(motion.execute(obs, 0, plan), s.drive);
    obs.troop[1].pose = integrate_unicycle(obs.troop[1].pose, u, s.dt);
    closest = std::min(closest, (obs.troop[1].pose.position() - standing).norm());
  }
  EXPECT_GE(closest, 2 * s.drive.body_radius + 0.02);
  EXPECT_LT((obs.troop[1].pose.position() - slot).norm(), 0.05);
}

// Troop 2 of the head-on scenario (a wedge of three) re-forming after its
// leader, standing, turned a quarter turn (as seed 2027 of eight-random had
// it): follower 1 must go north past follower 2's way west to its slot, and
// faces against it. Both step by their own TroopMotion (no rays here: only
// the plan keeps them apart); how close they come and how far each ends from
// its slot.
struct Reforming {
  double closest = 1e9;
  double left = 0;  ///< m, the larger of the two followers' distances to their slots
};
Reforming reform(const Scenario& s, const TroopSpec& t) {
  std::vector<RobotState> troop = at_start(s, t);
  const Pose2 lead{0, 0, 0};
  const auto at = [&](double x, double y, double th) { return Pose2{x, y, th}; };
  troop[0].pose = lead;
  troop[1].pose = at(-0.09, -0.20, 0.16);
  troop[2].pose = at(0.08, -0.17, 3.07);
  Observation obs;
  obs.troop = troop;
  TroopMotion one(s, t, 1), two(s, t, 2);
  const LocalInfo plan;
  Reforming out;
  for (int k = 0; k < 1200; ++k) {
    const Twist u1 = saturate(one.execute(obs, 0, plan), s.drive);
    const Twist u2 = saturate(two.execute(obs, 0, plan), s.drive);
    obs.troop[1].pose = integrate_unicycle(obs.troop[1].pose, u1, s.dt);
    obs.troop[2].pose = integrate_unicycle(obs.troop[2].pose, u2, s.dt);
    out.closest =
        std::min(out.closest, (obs.troop[1].pose.position() - obs.troop[2].pose.position()).norm());
  }
  for (std::size_t i : {1u, 2u}) {
    const Vec2 slot = slot_point(lead, slot_relative(t.formation, 0, i, s.sbc.d));
    out.left = std::max(out.left, (obs.troop[i].pose.position() - slot).norm());
  }
  return out;
}

// The later follower goes round the earlier one that faces against its way:
// they never touch (2 r; without the rule they pass 2.6 cm apart, centre to
// centre), and both end on their slots.
TEST(BrainParts, AFollowerGoesRoundAnEarlierMateComingAcrossItsWay) {
  const Scenario s = head_on();
  const Reforming r = reform(s, s.troops.back());
  EXPECT_GT(r.closest, 2 * s.drive.body_radius);
  EXPECT_LT(r.left, 0.05);
}

// A troop of the four-way scenario (more than two troops) that has turned
// back: its leader heads for its goal, and its followers stand where their
// slots were before the turn, now ahead of it (the formation mirrored through
// the leader). The three step by their own TroopMotion for 40 s: the leader
// waits for its followers to come round it, and the troop then goes on in
// formation. Without the wait the leader drives into them (1 cm apart,
// centre to centre: this harness has no bodies; a run's would stand nose to
// nose).
struct TurnedBack {
  double closest = 1e9;  ///< m, centre to centre, over every pair
  double gone = 0;       ///< m the leader got nearer its goal
  double left = 0;       ///< m, the farther follower from its slot at the end
};
// The troop's live robots step by their own TroopMotion for 40 s, `leader`
// leading for `goal`: how close two came, how far the leader got, how far
// the farther follower ends from its slot.
TurnedBack step_troop(const Scenario& s, const TroopSpec& t, const std::vector<RobotState>& troop,
                      std::size_t leader, const Vec2& goal) {
  Observation obs;
  obs.troop = troop;
  std::vector<TroopMotion> robots;
  for (std::size_t i = 0; i < troop.size(); ++i) robots.emplace_back(s, t, i);
  TurnedBack out;
  const double from = (goal - troop[leader].pose.position()).norm();
  for (int k = 0; k < 800; ++k) {
    std::vector<Twist> u(troop.size());
    for (std::size_t i = 0; i < troop.size(); ++i)
      if (!troop[i].lost) u[i] = saturate(robots[i].execute(obs, leader, LocalInfo{}), s.drive);
    for (std::size_t i = 0; i < troop.size(); ++i)
      obs.troop[i].pose = integrate_unicycle(obs.troop[i].pose, u[i], s.dt);
    for (std::size_t i = 0; i < troop.size(); ++i)
      for (std::size_t j = i + 1; j < troop.size(); ++j)
        if (!troop[i].lost && !troop[j].lost)
          out.closest = std::min(
              out.closest, (obs.troop[i].pose.position() - obs.troop[j].pose.position()).norm());
  }
  out.gone = from - (goal - obs.troop[leader].pose.position()).norm();
  for (std::size_t i = leader + 1; i < troop.size(); ++i) {
    const Vec2 slot =
        slot_point(obs.troop[leader].pose, slot_relative(t.formation, leader, i, s.sbc.d));
    out.left = std::max(out.left, (obs.troop[i].pose.position() - slot).norm());
  }
  return out;
}

TurnedBack turn_back(const Scenario& s, const TroopSpec& t) {
  std::vector<RobotState> troop = at_start(s, t);
  const Vec2 goal = goal_pose(s, t, 0).position();
  const Vec2 at = troop[0].pose.position();
  const double heading = std::atan2((goal - at).y(), (goal - at).x());
  troop[0].pose.theta = heading;
  for (std::size_t i = 1; i < troop.size(); ++i) {
    const Vec2 slot = slot_point(troop[0].pose, slot_relative(t.formation, 0, i, s.sbc.d));
    const Vec2 ahead = at - (slot - at);
    troop[i].pose = {ahead.x(), ahead.y(), heading + M_PI};
  }
  return step_troop(s, t, troop, 0, goal);
}

TEST(BrainParts, ALeaderThatTurnedBackWaitsForItsFollowersToComeRound) {
  Scenario s = test::shipped_scenario("four-way");
  ASSERT_GT(s.troops.size(), 2u);
  // A column: turned back, both followers stand on the leader's way.
  TroopSpec& t = s.troops.front();
  t.formation = make_formation("column", t.robots.size() - 1, 0.14, s.sbc.d);
  const TurnedBack r = turn_back(s, t);
  EXPECT_GT(r.closest, 2 * s.drive.body_radius);
  EXPECT_GT(r.gone, 1.0);
  EXPECT_LT(r.left, 0.05);
}

// A successor of the four-way scenario (its leader lost far behind) turned
// 0.95 rad left off its way, its follower standing in its slot, abeam on the
// right 0.24 m off (the lost leader's place is empty), turned against the
// leader's heading, so that its centre, sbc.d behind its control point on the
// slot, lies on the first metres of the leader's way (as 103 stood). The two
// step by their own TroopMotion for 40 s: the leader turns toward its way on
// the spot, the slot swings off the way, and the troop goes on. Waiting as it
// stood, the leader waited for a follower that stood in its slot: neither
// moved (four-way, 101 lost at 350).
TurnedBack turned_off_its_way(const Scenario& s, const TroopSpec& t) {
  std::vector<RobotState> troop = at_start(s, t);
  const Vec2 goal = goal_pose(s, t, 1).position();
  const Vec2 at = troop[1].pose.position();
  troop[0].lost = true;
  troop[0].pose = {at.x() - 1.0, at.y() - 1.0, 0};
  troop[1].pose.theta = std::atan2((goal - at).y(), (goal - at).x()) + 0.95;
  const Vec2 slot = slot_point(troop[1].pose, slot_relative(t.formation, 1, 2, s.sbc.d));
  const double facing = troop[1].pose.theta - 2.66;
  troop[2].pose = {slot.x() - s.sbc.d * std::cos(facing), slot.y() - s.sbc.d * std::sin(facing),
                   facing};
  return step_troop(s, t, troop, 1, goal);
}

TEST(BrainParts, ALeaderTurnedOffItsWayTurnsToItBeforeItWaitsForAFollower) {
  const Scenario s = test::shipped_scenario("four-way");
  ASSERT_GT(s.troops.size(), 2u);
  const TroopSpec& t = s.troops.front();
  ASSERT_EQ(t.robots.size(), 3u);
  const TurnedBack r = turned_off_its_way(s, t);
  EXPECT_GT(r.closest, 2 * s.drive.body_radius);
  EXPECT_GT(r.gone, 1.0);
  EXPECT_LT(r.left, 0.05);
}

}  // namespace
}  // namespace shoal
