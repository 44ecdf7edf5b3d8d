// Unit tests of TroopBrain's parts on their own (core/method/motion, reunion,
// pair_decision), on plain states and plans of the head-on scenario: no
// TroopBrain, no World.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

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
#include "scenario/scenario_loader.h"
#include "troop_samples.h"

namespace shoal {
namespace {

Scenario head_on() {
  return load_scenario_file(std::string(SHOAL_SOURCE_DIR) + "/scenarios/paper-head-on.yaml");
}

/// Troop t's robots on their start poses.
std::vector<RobotState> at_start(const Scenario& s, const TroopSpec& t) {
  std::vector<RobotState> troop;
  for (std::size_t i = 0; i < t.robots.size(); ++i) {
    RobotState st;
    st.id = t.robots[i];
    st.troop = t.id;
    st.pose = start_pose(s, t, i);
    troop.push_back(st);
  }
  return troop;
}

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
  const Scenario s = load_scenario_file(std::string(SHOAL_SOURCE_DIR) + "/scenarios/four-way.yaml");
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
  const Scenario s = load_scenario_file(std::string(SHOAL_SOURCE_DIR) + "/scenarios/four-way.yaml");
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
  Scenario s = load_scenario_file(std::string(SHOAL_SOURCE_DIR) + "/scenarios/four-way.yaml");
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
  const Scenario s = load_scenario_file(std::string(SHOAL_SOURCE_DIR) + "/scenarios/four-way.yaml");
  ASSERT_GT(s.troops.size(), 2u);
  const TroopSpec& t = s.troops.front();
  ASSERT_EQ(t.robots.size(), 3u);
  const TurnedBack r = turned_off_its_way(s, t);
  EXPECT_GT(r.closest, 2 * s.drive.body_radius);
  EXPECT_GT(r.gone, 1.0);
  EXPECT_LT(r.left, 0.05);
}

TEST(BrainParts, ClearingARiskSendsABypassToItsReunion) {
  LocalInfo p;
  p.risk = p.priority = true;
  p.epoch = 7;
  p.speed_cap = 0.02;
  p.route_shift = 0.1;
  p.maneuver = Maneuver::yield;
  p.mode = TroopMode::bifurcation;
  PairDecision::clear_risk(p);
  EXPECT_FALSE(p.risk);
  EXPECT_FALSE(p.priority);
  EXPECT_EQ(p.epoch, 0u);
  EXPECT_EQ(p.speed_cap, -1);
  EXPECT_EQ(p.route_shift, 0);
  EXPECT_EQ(p.maneuver, Maneuver::none);
  EXPECT_EQ(p.mode, TroopMode::unification);
}

TEST(BrainParts, NoFreshPeerSampleDecidesNothing) {
  const Scenario s = head_on();
  const auto rules = make_strategy_rules(s.strategy);
  PairDecision pair(s, s.troops[0]);
  Observation obs;
  obs.tick = 10;
  obs.troop = at_start(s, s.troops[0]);
  GroupInfo own, peer;
  own.troop = s.troops[0].id;
  own.tick = 9;
  peer.troop = s.troops[1].id;
  peer.tick = 5;  // stale
  obs.groups_prev = {peer};
  LocalInfo p;
  EXPECT_EQ(pair.decide(p, obs, own, nullptr, *rules), nullptr);
  EXPECT_FALSE(p.risk);
}

TEST(BrainParts, ATroopInOneSetIsReunited) {
  const Scenario s = head_on();
  const TroopSpec& t = s.troops.front();
  const auto rules = make_strategy_rules(s.strategy);
  Reunion reunion(s, t);
  Observation obs;
  obs.troop = at_start(s, t);
  LocalInfo p;
  p.mode = TroopMode::unification;
  p.speed_cap = 0.01;
  p.assignments.push_back({});
  reunion.unify(p, obs, 0, *rules);
  EXPECT_EQ(p.mode, TroopMode::reaching);
  EXPECT_TRUE(p.assignments.empty());
  EXPECT_EQ(p.speed_cap, -1);
}

TEST(BrainParts, AStrayRobotSteersAloneForItsSlot) {
  const Scenario s = head_on();
  const TroopSpec& t = s.troops.front();
  const auto rules = make_strategy_rules(s.strategy);
  Reunion reunion(s, t);
  Observation obs;
  obs.troop = at_start(s, t);
  obs.troop.back().pose.y += 1.0;  // far from every other robot: a set of its own
  LocalInfo p;
  p.mode = TroopMode::unification;
  reunion.unify(p, obs, 0, *rules);
  EXPECT_EQ(p.mode, TroopMode::unification);
  ASSERT_EQ(p.assignments.size(), t.robots.size());
  // Reunion at full speed: the leader is not slowed for the others.
  EXPECT_DOUBLE_EQ(p.speed_cap, t.cruise_speed);
  for (const Assignment& a : p.assignments) {
    if (a.robot == t.robots.front()) {
      EXPECT_EQ(a.role, Role::route);
    }
    if (a.robot == t.robots.back()) {
      EXPECT_EQ(a.role, Role::slot);
    }
  }
}

}  // namespace
}  // namespace shoal
