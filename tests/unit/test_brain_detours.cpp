// Unit tests of TroopBrain's parts on their own (core/method/motion): a
// leader's way ahead and the detours it plans round a wreck or a standing
// troop, on plain states of the head-on scenario: no TroopBrain, no World.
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

/// The leader, troop[0], lost 15 cm ahead of robot 1 on its straight way to
/// `to`, where it stays (a wreck); returns where.
Vec2 lose_leader_ahead(std::vector<RobotState>& troop, const Vec2& to) {
  const Vec2 from = troop[1].pose.position();
  const Vec2 wreck = from + 0.15 * (to - from).normalized();
  troop[0].lost = true;
  troop[0].pose = {wreck.x(), wreck.y(), troop[1].pose.theta};
  return wreck;
}

/// The troop's GroupInfo(k-1) led by troop[first], its robots from `first`
/// on: 0 with every robot live, 1 once the leader, troop[0], is lost.
GroupInfo sample_led_by(const Scenario& s, const TroopSpec& t, const std::vector<RobotState>& troop,
                        std::size_t first) {
  GroupInfo own;
  own.troop = t.id;
  own.target = t.target;
  own.leader = troop[first].id;
  own.leader_pose = troop[first].pose;
  for (std::size_t i = first; i < troop.size(); ++i)
    own.hull.push_back({troop[i].id, troop[i].pose});
  own.hull_radius = formation_radius(s, t);
  return own;
}

/// Troop 1 of the head-on scenario at its start with its leader lost 15 cm
/// ahead of its successor (robot 1), which is to go round the wreck: what
/// the successor's TroopMotion needs.
class SuccessorBehindWreck : public ::testing::Test {
 protected:
  Scenario s = head_on();
  const TroopSpec& t = s.troops.front();
  std::shared_ptr<const StrategyRules> rules = make_strategy_rules(s.strategy);
  std::vector<RobotState> troop = at_start(s, t);
  Vec2 from = troop[1].pose.position();
  Vec2 to = goal_pose(s, t, 1).position();
  Vec2 wreck = lose_leader_ahead(troop, to);
  GroupInfo own = sample_led_by(s, t, troop, 1);
};

TEST(BrainParts, RobotIndexFollowsTheTroopOrder) {
  const Scenario s = head_on();
  const TroopSpec& t = s.troops.front();
  for (std::size_t i = 0; i < t.robots.size(); ++i) EXPECT_EQ(robot_index(t, t.robots[i]), i);
  EXPECT_EQ(robot_index(t, 9999), t.robots.size());
  EXPECT_GT(formation_radius(s, t), 0);
}

TEST(BrainParts, WayAheadWithoutDetourIsStraightToTheOwnGoal) {
  const Scenario s = head_on();
  const TroopSpec& t = s.troops.front();
  const TroopMotion motion(s, t, 0);
  const RobotState me = at_start(s, t).front();
  const std::vector<Vec2> way = motion.way_ahead(me);
  ASSERT_EQ(way.size(), 2u);
  EXPECT_EQ(way[0], me.pose.position());
  EXPECT_EQ(way[1], goal_pose(s, t, 0).position());
  EXPECT_EQ(motion.detour_around(), 0u);
}

// A leader lost on the successor's straight way stays there (a wreck): the
// successor's way goes round it, far enough for the formation behind it, and
// is straight again once nothing stands on it. Without the wreck on its way:
// straight.
TEST_F(SuccessorBehindWreck, ASuccessorGoesRoundTheWreckOfItsPredecessor) {
  Observation obs;
  obs.troop = troop;

  TroopMotion motion(s, t, 1);
  motion.go_round_parked(obs, TroopMode::maintenance, &own, *rules);
  EXPECT_EQ(motion.detour_around(), t.id);
  // The way as driven once the route is taken up.
  motion.execute(obs, 1, LocalInfo{});
  const std::vector<Vec2> way = motion.way_on(troop[1]);
  ASSERT_GT(way.size(), 2u);
  EXPECT_LT((way.back() - to).norm(), 1e-9);
  // It starts 15 cm behind the wreck and never gets closer; once out to the
  // formation's radius and a body (as from a parked troop's robots), it stays out.
  const Polyline path(way);
  const double keep = formation_radius(s, t) + 2 * s.drive.body_radius;
  bool out = false;
  for (double at = 0; at <= path.length(); at += 0.005) {
    const double d = (path.point(at) - wreck).norm();
    EXPECT_GE(d, 0.15 - 0.01) << at;
    if (out) {
      EXPECT_GE(d, keep) << at;
    }
    out = out || d >= keep;
  }
  EXPECT_TRUE(out);

  // Past it (the troop ahead of the wreck): the detour ends.
  for (auto& h : own.hull) h.pose.x += (to - from).x() * 0.5, h.pose.y += (to - from).y() * 0.5;
  own.leader_pose = own.hull.front().pose;
  obs.troop[1].pose = own.leader_pose;
  motion.go_round_parked(obs, TroopMode::maintenance, &own, *rules);
  motion.end_detour(obs, TroopMode::maintenance, &own);
  EXPECT_EQ(motion.detour_around(), 0u);

  // A wreck beside the way, not on it: no detour.
  TroopMotion beside(s, t, 1);
  GroupInfo start = own;
  start.leader_pose = troop[1].pose;
  start.hull.clear();
  for (std::size_t i = 1; i < troop.size(); ++i) start.hull.push_back({troop[i].id, troop[i].pose});
  const Vec2 n(-(to - from).normalized().y(), (to - from).normalized().x());
  obs.troop = troop;
  const Vec2 aside = wreck + 0.6 * n;
  obs.troop[0].pose = {aside.x(), aside.y(), 0};
  beside.go_round_parked(obs, TroopMode::maintenance, &start, *rules);
  EXPECT_EQ(beside.detour_around(), 0u);
}

// A detour the successor drives on is kept while what newly stands leaves it
// the room it was planned with, and planned anew once something stands in
// that room: troops that wait stand and go on tick by tick, and a path planned
// anew each time turns the leader back and forth until it stands nose to a
// parked robot, with no way forward.
TEST_F(SuccessorBehindWreck, ADetourIsKeptWhileWhatStandsLeavesItRoom) {
  const Vec2 u = (to - from).normalized();
  const Vec2 n(-u.y(), u.x());
  Observation obs;
  obs.troop = troop;
  TroopMotion motion(s, t, 1);
  motion.go_round_parked(obs, TroopMode::maintenance, &own, *rules);
  motion.execute(obs, 1, LocalInfo{});
  const std::vector<Vec2> first = motion.way_on(troop[1]);
  ASSERT_GT(first.size(), 2u);
  // The side the detour passes the wreck on, and how far out it goes.
  double out = 0;
  for (const Vec2& q : first)
    if (std::abs((q - from).dot(n)) > std::abs(out)) out = (q - from).dot(n);
  ASSERT_NE(out, 0);
  const double keep = formation_radius(s, t) + 2 * s.drive.body_radius;

  // The leader a little way along it (a path planned from here would be
  // another): the way on is the rest of the detour.
  const Vec2 along = first[3];
  const Vec2 heading = first[4] - first[3];
  obs.troop[1].pose = {along.x(), along.y(), std::atan2(heading.y(), heading.x())};
  own.leader_pose = obs.troop[1].pose;
  own.hull.front().pose = obs.troop[1].pose;
  motion.execute(obs, 1, LocalInfo{});
  const std::vector<Vec2> rest = motion.way_on(obs.troop[1]);

  // A second wreck on the straight way, on the side the detour does not take:
  // the detour keeps its room from it, and is kept as it is.
  const Vec2 far_side = wreck - std::copysign(0.2, out) * n;
  ASSERT_GE(path_clearance(Polyline(first), {far_side}),
            std::min(keep, (far_side - from).norm()) - 0.01);
  obs.wrecks.push_back({9001, far_side});
  motion.go_round_parked(obs, TroopMode::maintenance, &own, *rules);
  motion.execute(obs, 1, LocalInfo{});
  EXPECT_EQ(motion.way_on(obs.troop[1]), rest);

  // A third on the detour itself: planned anew, clear of all three.
  std::size_t widest = 0;
  for (std::size_t i = 0; i < first.size(); ++i)
    if (std::abs((first[i] - from).dot(n)) > std::abs((first[widest] - from).dot(n))) widest = i;
  const Vec2 on_it = first[widest];
  obs.wrecks.push_back({9002, on_it});
  motion.go_round_parked(obs, TroopMode::maintenance, &own, *rules);
  motion.execute(obs, 1, LocalInfo{});
  const std::vector<Vec2> second = motion.way_on(obs.troop[1]);
  ASSERT_NE(second, rest);
  EXPECT_GT(path_clearance(Polyline(second), {on_it}), 2 * s.drive.body_radius);
}

// With more than two troops a leader goes round a troop that stands on its
// way. That troop may go on and stand again elsewhere: on the detour itself,
// the same troop blocking it as before, the detour is planned anew, clear of
// where it stands now (eight-random seed 55 at 12 troops: the leader kept
// its old detour and drove into a leader that had stopped on it since).
TEST(BrainParts, ADetourIsPlannedAnewWhenTheTroopItGoesRoundStandsOnIt) {
  const Scenario s = test::shipped_scenario("four-way");
  const TroopSpec& t = s.troops.front();
  const std::shared_ptr<const StrategyRules> rules = make_strategy_rules(s.strategy);
  const std::vector<RobotState> troop = at_start(s, t);
  const GroupInfo own = sample_led_by(s, t, troop, 0);
  const Vec2 from = troop[0].pose.position();
  const Vec2 to = goal_pose(s, t, 0).position();
  const ClaimParams cp = claim_params(s);
  const TroopId other = s.troops[1].id;
  const auto standing_at = [&](const Vec2& centre) {
    GroupInfo g = test::wedge_troop(other, centre, centre + Vec2(0, 1), 1, 0);
    std::vector<Vec2> at;
    for (const auto& h : g.hull) at.push_back(h.pose.position());
    g.claim = stopped_claim(at, 0, cp);
    return g;
  };
  Observation obs;
  obs.troop = troop;
  obs.groups_prev = {standing_at(from + 0.5 * (to - from))};
  TroopMotion motion(s, t, 0);
  motion.go_round_parked(obs, TroopMode::maintenance, &own, *rules);
  ASSERT_EQ(motion.detour_around(), other);
  motion.execute(obs, 0, LocalInfo{});
  const std::vector<Vec2> first = motion.way_on(troop[0]);
  ASSERT_GT(first.size(), 2u);
  // It stands again, on the detour's point farthest off the straight way.
  const Vec2 n = Vec2(-(to - from).y(), (to - from).x()).normalized();
  std::size_t widest = 0;
  for (std::size_t i = 0; i < first.size(); ++i)
    if (std::abs((first[i] - from).dot(n)) > std::abs((first[widest] - from).dot(n))) widest = i;
  const GroupInfo moved = standing_at(first[widest]);
  obs.groups_prev = {moved};
  motion.go_round_parked(obs, TroopMode::maintenance, &own, *rules);
  motion.execute(obs, 0, LocalInfo{});
  const std::vector<Vec2> second = motion.way_on(troop[0]);
  ASSERT_NE(second, first);
  std::vector<Vec2> robots;
  for (const auto& h : moved.hull) robots.push_back(h.pose.position());
  EXPECT_GT(path_clearance(Polyline(second), robots), 2 * s.drive.body_radius + 0.02);
}

// A parked troop stands across the whole way but for a gap too narrow for
// the formation and wide enough for one robot: the leader's detour goes
// through the gap, its followers going round what stands on their own. With
// no detour the leader drove straight on into the parked troop (fresh
// 12-troop seed 4058).
TEST(BrainParts, WithNoRoomForItsFormationALeaderDetoursWithRoomForItself) {
  const Scenario s = test::shipped_scenario("four-way");
  const TroopSpec& t = s.troops.front();
  const std::shared_ptr<const StrategyRules> rules = make_strategy_rules(s.strategy);
  const std::vector<RobotState> troop = at_start(s, t);
  const GroupInfo own = sample_led_by(s, t, troop, 0);
  const Vec2 from = troop[0].pose.position();
  const Vec2 to = goal_pose(s, t, 0).position();
  const Vec2 u = (to - from).normalized();
  const Vec2 n(-u.y(), u.x());
  const Vec2 mid = from + 0.5 * (to - from);
  // A wall of parked robots 4 cm apart, 3 m each side of the way, with a
  // gap of 0.30 m (centre to centre) where the way crosses it.
  GroupInfo wall;
  wall.troop = s.troops[1].id;
  wall.mode = TroopMode::arrived;
  wall.target = mid + 3.0 * n;
  wall.centroid = wall.target;
  std::vector<Vec2> robots;
  for (double a = 0.15; a <= 3.0; a += 0.04)
    for (double side : {-1.0, 1.0}) robots.push_back(mid + side * a * n);
  for (const Vec2& q : robots)
    wall.hull.push_back({static_cast<RobotId>(9000 + wall.hull.size()), {q.x(), q.y(), 0}});
  wall.leader_pose = wall.hull.front().pose;
  Observation obs;
  obs.troop = troop;
  obs.groups_prev = {wall};
  TroopMotion motion(s, t, 0);
  motion.go_round_parked(obs, TroopMode::maintenance, &own, *rules);
  ASSERT_EQ(motion.detour_around(), wall.troop);
  motion.execute(obs, 0, LocalInfo{});
  const std::vector<Vec2> way = motion.way_on(troop[0]);
  ASSERT_GT(way.size(), 2u);
  EXPECT_LT((way.back() - to).norm(), 1e-9);
  EXPECT_GE(path_clearance(Polyline(way), robots), 2 * s.drive.body_radius + 0.02);
}

// Follower 1 starts 0.5 m behind its slot, its leader standing, and drives
// for the slot by the plan; how close it comes to `standing` on the way, and
// where it ends (after 60 s).

}  // namespace
}  // namespace shoal
