// The wire boundary (docs/architecture.md "Layers", "Bad input"):
// a sample with a non-finite number, an unknown robot, a robot in the wrong
// troop, a negative ray, an oversized sequence or an out-of-range enum is
// rejected by from_msg and counted, never acted on; valid samples pass through
// to_msg/from_msg bit for bit; the Scenario message checks its hash.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "convert.h"
#include "dds_probe.h"
#include "method/troop_brain.h"
#include "participant.h"
#include "run_protocol.h"
#include "scenario/scenario_loader.h"
#include "test_domain.h"
#include "topics.h"
#include "wire_limits.h"
#include "world/recording.h"
#include "world/world.h"

namespace shoal {
namespace {

// The partitions of a run of the test's own.
const topics::RunPartitions kParts("test-run");

using namespace std::chrono_literals;
using test::options;
using test::Probe;
using test::test_domain_id;
using test::wait_for;

constexpr auto kArrival = 3000ms;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string one_troop_path() {
  return std::string(SHOAL_SOURCE_DIR) + "/scenarios/one-troop.yaml";
}

template <class M>
bool matched(const Writer<M>& w) {
  eprosima::fastdds::dds::PublicationMatchedStatus st;
  w.raw()->get_publication_matched_status(st);
  return st.current_count >= 1;
}

/// The one-troop scenario at tick 0: the World's initial states of the troop
/// (in the troop's order) and the leader's Decision on them.
struct Tick0 {
  std::vector<RobotState> troop;
  Decision leader;
};
Tick0 tick0(const Scenario& s) {
  const World world = World::from_scenario(s);
  TroopBrain brain(s, s.troops.at(0).robots.front());
  Observation obs;
  obs.tick = world.tick();
  for (RobotId id : brain.troop_robots())
    obs.troop.push_back(world.states().at(world.index_of(id)));
  Decision d = brain.step(obs);
  return {obs.troop, d};
}

/// A message through CDR and back, as the wire carries it (no network).
template <class M>
M through_cdr(const M& m) {
  typename TopicType<M>::Support ts;
  M& in = const_cast<M&>(m);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(ts.getSerializedSizeProvider(&in)());
  EXPECT_TRUE(ts.serialize(&in, &payload));
  M out;
  EXPECT_TRUE(ts.deserialize(&payload, &out));
  return out;
}

// --- bit-for-bit comparison of core values ---------------------------------

::testing::AssertionResult same_bits(const char* a_expr, const char* b_expr, double a, double b) {
  if (std::memcmp(&a, &b, sizeof a) == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << a_expr << " = " << a << " and " << b_expr << " = " << b << " differ in their bits";
}
#define EXPECT_BITS(a, b) EXPECT_PRED_FORMAT2(same_bits, a, b)

void expect_bits(const Pose2& a, const Pose2& b) {
  EXPECT_BITS(a.x, b.x);
  EXPECT_BITS(a.y, b.y);
  EXPECT_BITS(a.theta, b.theta);
}
void expect_bits(const Twist& a, const Twist& b) {
  EXPECT_BITS(a.v, b.v);
  EXPECT_BITS(a.w, b.w);
}
void expect_bits(const Vec2& a, const Vec2& b) {
  EXPECT_BITS(a.x(), b.x());
  EXPECT_BITS(a.y(), b.y());
}
void expect_bits(const RobotState& a, const RobotState& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.troop, b.troop);
  EXPECT_EQ(a.tick, b.tick);
  expect_bits(a.pose, b.pose);
  expect_bits(a.applied, b.applied);
  EXPECT_BITS(a.energy, b.energy);
  for (std::size_t i = 0; i < a.rays.size(); ++i) EXPECT_BITS(a.rays[i], b.rays[i]) << "ray " << i;
  EXPECT_EQ(a.arrived, b.arrived);
  EXPECT_EQ(a.lost, b.lost);
}
void expect_bits(const WheelCommand& a, const WheelCommand& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.tick, b.tick);
  EXPECT_BITS(a.wheels.left, b.wheels.left);
  EXPECT_BITS(a.wheels.right, b.wheels.right);
  EXPECT_EQ(a.avoiding, b.avoiding);
}
void expect_bits(const LocalInfo& a, const LocalInfo& b) {
  EXPECT_EQ(a.troop, b.troop);
  EXPECT_EQ(a.tick, b.tick);
  EXPECT_EQ(a.leader, b.leader);
  expect_bits(a.leader_pose, b.leader_pose);
  expect_bits(a.leader_twist, b.leader_twist);
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_EQ(a.priority, b.priority);
  EXPECT_EQ(a.risk, b.risk);
  ASSERT_EQ(a.assignments.size(), b.assignments.size());
  for (std::size_t i = 0; i < a.assignments.size(); ++i) {
    const Assignment &x = a.assignments[i], &y = b.assignments[i];
    EXPECT_EQ(x.robot, y.robot) << "assignment " << i;
    EXPECT_EQ(x.role, y.role) << "assignment " << i;
    EXPECT_EQ(x.ref, y.ref) << "assignment " << i;
    EXPECT_BITS(x.l_d, y.l_d);
    EXPECT_BITS(x.psi_d, y.psi_d);
    EXPECT_EQ(x.set, y.set) << "assignment " << i;
    ASSERT_EQ(x.via.has_value(), y.via.has_value()) << "assignment " << i;
    if (x.via) expect_bits(*x.via, *y.via);
    EXPECT_EQ(x.hold, y.hold) << "assignment " << i;
  }
  ASSERT_EQ(a.standing.size(), b.standing.size());
  for (std::size_t i = 0; i < a.standing.size(); ++i) expect_bits(a.standing[i], b.standing[i]);
  EXPECT_EQ(a.stand_still, b.stand_still);
  EXPECT_BITS(a.commit_speed, b.commit_speed);
}
void expect_bits(const Claim& a, const Claim& b) {
  ASSERT_EQ(a.entries.size(), b.entries.size());
  for (std::size_t i = 0; i < a.entries.size(); ++i) {
    const ClaimEntry& x = a.entries[i];
    const ClaimEntry& y = b.entries[i];
    EXPECT_EQ(x.from, y.from) << "claim entry " << i;
    EXPECT_EQ(x.to, y.to) << "claim entry " << i;
    ASSERT_EQ(x.region.size(), y.region.size()) << "claim entry " << i;
    for (std::size_t j = 0; j < x.region.size(); ++j) expect_bits(x.region[j], y.region[j]);
  }
}
void expect_bits(const GroupInfo& a, const GroupInfo& b) {
  EXPECT_EQ(a.troop, b.troop);
  EXPECT_EQ(a.tick, b.tick);
  EXPECT_EQ(a.leader, b.leader);
  expect_bits(a.target, b.target);
  EXPECT_BITS(a.initial_distance, b.initial_distance);
  EXPECT_BITS(a.remaining_distance, b.remaining_distance);
  EXPECT_BITS(a.energy, b.energy);
  EXPECT_BITS(a.cruise_speed, b.cruise_speed);
  EXPECT_EQ(a.size, b.size);
  expect_bits(a.leader_pose, b.leader_pose);
  expect_bits(a.leader_twist, b.leader_twist);
  ASSERT_EQ(a.hull.size(), b.hull.size());
  for (std::size_t i = 0; i < a.hull.size(); ++i) {
    EXPECT_EQ(a.hull[i].robot, b.hull[i].robot) << "hull " << i;
    expect_bits(a.hull[i].pose, b.hull[i].pose);
  }
  expect_bits(a.centroid, b.centroid);
  EXPECT_BITS(a.hull_radius, b.hull_radius);
  EXPECT_EQ(a.decision_epoch, b.decision_epoch);
  expect_bits(a.claim, b.claim);
  expect_bits(a.commit, b.commit);
  expect_bits(a.intent, b.intent);
  EXPECT_BITS(a.intent_speed, b.intent_speed);
}

/// core -> to_msg -> CDR -> from_msg -> core, which must accept it.
template <class T>
void expect_round_trip(const T& v, const WireContext& ctx) {
  const auto back = from_msg(through_cdr(to_msg(v)), ctx);
  ASSERT_TRUE(back.has_value());
  expect_bits(v, *back);
}

// --- rejected samples through real DDS -------------------------------------

/// A GroupInfo with `n` hull postures, each naming a robot of the troop.
msg::GroupInfo with_hull(msg::GroupInfo m, std::size_t n, const std::vector<RobotState>& troop,
                         Tick tick) {
  m.tick(tick);
  m.hull().clear();
  for (std::size_t i = 0; i < n; ++i) {
    msg::Posture p;
    p.robot_id(troop[i % troop.size()].id);
    p.pose().x(0.001 * static_cast<double>(i));
    p.pose().y(troop[i % troop.size()].pose.y);
    m.hull().push_back(p);
  }
  return m;
}

TEST(WireValidation, BadSamplesAreRejectedAndCountedThroughDds) {
  const Scenario s = load_scenario_file(one_troop_path());
  const Tick0 t0 = tick0(s);
  ASSERT_EQ(t0.troop.size(), 7u);
  ASSERT_TRUE(t0.leader.local.has_value());
  ASSERT_TRUE(t0.leader.group.has_value());
  RejectCounter rejects;
  const WireContext ctx = wire_context(s, &rejects);

  Probe<msg::RobotState> states;
  Probe<msg::GroupInfo> groups;
  Probe<msg::LocalInfo> locals;
  Probe<msg::WheelCommand> commands;
  Participant sub(options("wire-sub"));
  Participant pub(options("wire-pub"));
  const std::string troop = kParts.troop(1);
  states.open(sub, topics::kRobotState, troop, "state_reader");
  groups.open(sub, topics::kGroupInfo, kParts.global(), "info_reader");
  locals.open(sub, topics::kLocalInfo, troop, "info_reader");
  commands.open(sub, topics::kWheelCommand, kParts.actuation(), "command_reader");
  auto states_out = pub.writer<msg::RobotState>(topics::kRobotState, troop, "state_writer");
  auto groups_out = pub.writer<msg::GroupInfo>(topics::kGroupInfo, kParts.global(), "info_writer");
  auto locals_out = pub.writer<msg::LocalInfo>(topics::kLocalInfo, troop, "info_writer");
  auto commands_out =
      pub.writer<msg::WheelCommand>(topics::kWheelCommand, kParts.actuation(), "command_writer");
  // WheelCommand is volatile: a sample written before the match is lost.
  ASSERT_TRUE(wait_for(
      [&] {
        return matched(*states_out) && matched(*groups_out) && matched(*locals_out) &&
               matched(*commands_out);
      },
      kArrival));

  // Every sample carries a distinct tick, by which the verdicts are checked
  // (take() visits instances in key order, not in publication order).
  std::map<Tick, bool> state_ok, group_ok, local_ok, command_ok;  // tick -> must be accepted

  // RobotState, valid ones interleaved with the bad ones.
  auto state = [&](std::size_t i, Tick k) {
    msg::RobotState m = to_msg(t0.troop.at(i));
    m.tick(k);
    return m;
  };
  auto send_state = [&](const msg::RobotState& m, bool ok) {
    state_ok[m.tick()] = ok;
    return states_out->write(m);
  };
  ASSERT_TRUE(send_state(state(1, 1), true));
  msg::RobotState nan_pose = state(1, 2);
  nan_pose.pose().x(kNaN);
  ASSERT_TRUE(send_state(nan_pose, false));
  ASSERT_TRUE(send_state(state(2, 3), true));
  msg::RobotState unknown = state(3, 4);
  unknown.robot_id(99);
  ASSERT_TRUE(send_state(unknown, false));
  msg::RobotState wrong_troop = state(4, 5);
  wrong_troop.troop_id(2);
  ASSERT_TRUE(send_state(wrong_troop, false));
  msg::RobotState negative_ray = state(5, 6);
  negative_ray.rays()[3] = -0.01;
  ASSERT_TRUE(send_state(negative_ray, false));
  ASSERT_TRUE(send_state(state(6, 7), true));

  // GroupInfo: the leader's, then 40 and 64 hull postures (within the IDL
  // bound of 64), then 65 and 300 (beyond it). Measured with Fast DDS 2.9.1:
  // GroupInfo is generated as a bounded type, so the DataWriter serializes
  // into a payload sized for the largest sample (64 postures, a full claim and
  // full cluster orders); 300 postures run out of room and write() returns false, nothing goes on
  // the wire; 65 fit in the room an empty claim leaves, so the reader gets them. The receive side
  // checks no bound (deserialize takes 100 postures, below), so a peer built from another IDL could
  // still send them: those two cases go through from_msg directly, on messages deserialized from
  // CDR as a reader deserializes them.
  const msg::GroupInfo group = to_msg(*t0.leader.group);
  ASSERT_TRUE(groups_out->write(group));
  group_ok[group.tick()] = true;
  ASSERT_TRUE(groups_out->write(with_hull(group, 40, t0.troop, 1)));
  group_ok[1] = true;
  ASSERT_TRUE(groups_out->write(with_hull(group, 64, t0.troop, 5)));  // exactly the bound
  group_ok[5] = true;
  // 65 postures fit the payload when the claim leaves its room unused, so the
  // sample goes out and the reader refuses it; 300 do not fit at all.
  ASSERT_TRUE(groups_out->write(with_hull(group, 65, t0.troop, 2)));
  group_ok[2] = false;
  EXPECT_FALSE(groups_out->write(with_hull(group, 300, t0.troop, 3)));
  ASSERT_TRUE(groups_out->write(with_hull(group, 7, t0.troop, 4)));
  group_ok[4] = true;

  // LocalInfo with mode 9 (TroopMode has five values).
  msg::LocalInfo local = to_msg(*t0.leader.local);
  ASSERT_TRUE(locals_out->write(local));
  local_ok[local.tick()] = true;
  msg::LocalInfo bad_mode = local;
  bad_mode.tick(1);
  bad_mode.mode(9);
  ASSERT_TRUE(locals_out->write(bad_mode));
  local_ok[1] = false;
  local.tick(2);
  ASSERT_TRUE(locals_out->write(local));
  local_ok[2] = true;

  // WheelCommand with an infinite wheel speed.
  msg::WheelCommand command = to_msg(t0.leader.command);
  ASSERT_TRUE(commands_out->write(command));
  command_ok[command.tick()] = true;
  msg::WheelCommand infinite = command;
  infinite.tick(1);
  infinite.v_left(kInf);
  ASSERT_TRUE(commands_out->write(infinite));
  command_ok[1] = false;
  command.tick(2);
  ASSERT_TRUE(commands_out->write(command));
  command_ok[2] = true;

  ASSERT_TRUE(wait_for(
      [&] {
        const bool a = states.drain() >= state_ok.size();
        const bool b = groups.drain() >= group_ok.size();
        const bool c = locals.drain() >= local_ok.size();
        const bool d = commands.drain() >= command_ok.size();
        return a && b && c && d;
      },
      kArrival))
      << "received " << states.got.size() << "/" << state_ok.size() << " RobotState, "
      << groups.got.size() << "/" << group_ok.size() << " GroupInfo, " << locals.got.size() << "/"
      << local_ok.size() << " LocalInfo, " << commands.got.size() << "/" << command_ok.size()
      << " WheelCommand";
  EXPECT_EQ(rejects.total(), 0u) << "nothing is judged before from_msg";

  // Each received sample through the boundary; what is accepted is what was sent.
  std::map<Tick, bool> state_verdict, group_verdict, local_verdict, command_verdict;
  for (const auto& m : states.got) {
    const auto v = from_msg(m, ctx);
    state_verdict[m.tick()] = v.has_value();
    if (!v) continue;
    const auto sent = std::find_if(t0.troop.begin(), t0.troop.end(),
                                   [&](const RobotState& x) { return x.id == v->id; });
    ASSERT_NE(sent, t0.troop.end());
    EXPECT_EQ(v->pose, sent->pose);
    EXPECT_EQ(v->rays, sent->rays);
  }
  for (const auto& m : groups.got) {
    const auto v = from_msg(m, ctx);
    group_verdict[m.tick()] = v.has_value();
    if (v) {
      EXPECT_EQ(v->hull.size(), m.hull().size());
    }
  }
  for (const auto& m : locals.got) local_verdict[m.tick()] = from_msg(m, ctx).has_value();
  for (const auto& m : commands.got) {
    const auto v = from_msg(m, ctx);
    command_verdict[m.tick()] = v.has_value();
    if (v) {
      EXPECT_TRUE(std::isfinite(v->wheels.left) && std::isfinite(v->wheels.right));
    }
  }
  EXPECT_EQ(state_verdict, state_ok);
  EXPECT_EQ(group_verdict, group_ok);
  EXPECT_EQ(local_verdict, local_ok);
  EXPECT_EQ(command_verdict, command_ok);

  // The two hulls beyond the bound, as a reader would deserialize them.
  for (std::size_t n : {65u, 100u}) {
    const msg::GroupInfo oversized = through_cdr(with_hull(group, n, t0.troop, 10 + n));
    ASSERT_EQ(oversized.hull().size(), n) << "the receive side enforced the bound after all";
    EXPECT_FALSE(from_msg(oversized, ctx).has_value()) << n << " hull postures";
  }

  const std::map<std::string, std::uint64_t> causes{
      {"robot_state: non-finite pose", 1},
      {"robot_state: unknown robot id in robot_id", 1},
      {"robot_state: robot in the wrong troop", 1},
      {"robot_state: negative ray distance", 1},
      {"group_info: hull longer than its bound", 3},
      {"local_info: mode out of range", 1},
      {"wheel_command: non-finite v_left", 1},
  };
  EXPECT_EQ(rejects.total(), 9u);
  EXPECT_EQ(rejects.by_cause(), causes);
}

// --- round trip ---------------------------------------------------------------

TEST(WireValidation, RoundTripIsBitIdentical) {
  const Scenario s = load_scenario_file(one_troop_path());
  const Tick0 t0 = tick0(s);
  ASSERT_TRUE(t0.leader.local.has_value());
  ASSERT_TRUE(t0.leader.group.has_value());
  RejectCounter rejects;
  const WireContext ctx = wire_context(s, &rejects);
  // Doubles that a decimal or float detour would change.
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double third = 1.0 / 3.0;
  const double after_pi = std::nextafter(std::numbers::pi, 4.0);
  const double huge = std::numeric_limits<double>::max();

  {
    SCOPED_TRACE("RobotState");
    for (const RobotState& st : t0.troop) expect_round_trip(st, ctx);
    RobotState st;
    st.id = 7;
    st.troop = 1;
    st.tick = Tick{1} << 40;
    st.pose = {0.1, -0.0, after_pi};
    st.applied = {tiny, -third};
    st.energy = 1e300;
    st.rays = {0.0, tiny, 0.1, third, 0.09999999999999999, huge, 2.5e-17, 0.07};
    st.arrived = true;
    st.lost = true;
    expect_round_trip(st, ctx);
  }
  {
    SCOPED_TRACE("WheelCommand");
    expect_round_trip(t0.leader.command, ctx);
    WheelCommand c;
    c.id = 4;
    c.tick = 123456789;
    c.wheels = {-0.0, -tiny};
    c.avoiding = true;
    expect_round_trip(c, ctx);
    c.wheels = {third, -huge};
    expect_round_trip(c, ctx);
  }
  {
    SCOPED_TRACE("LocalInfo");
    expect_round_trip(*t0.leader.local, ctx);
    LocalInfo l = *t0.leader.local;
    l.leader_pose = {-third, tiny, -after_pi};
    l.leader_twist = {0.1, -0.0};
    l.priority = true;
    l.risk = true;
    for (std::uint8_t m = 0; m < kTroopModeCount; ++m) {
      l.mode = static_cast<TroopMode>(m);
      l.tick = m;
      expect_round_trip(l, ctx);
    }
    // Unification: roles, a flocker's frozen slot and a set leader's corner.
    l.mode = TroopMode::unification;
    for (std::size_t i = 0; i < t0.troop.size(); ++i) {
      Assignment a;
      a.robot = t0.troop[i].id;
      a.role = i == 0 ? Role::route : i == 1 ? Role::set_lead : Role::flock;
      a.ref = t0.troop[1].id;
      a.l_d = third;
      a.psi_d = -after_pi;
      a.set = static_cast<std::uint32_t>(i);
      if (i == 1) a.via = Vec2(-third, tiny);
      a.hold = i == 2;
      l.assignments.push_back(a);
    }
    expect_round_trip(l, ctx);
    // Other troops' standing robots, exactly the bound.
    for (std::size_t i = 0; i < kMaxStanding; ++i)
      l.standing.push_back({third * static_cast<double>(i), i % 2 ? -0.0 : tiny});
    expect_round_trip(l, ctx);
    l.stand_still = true;
    l.commit_speed = third;
    expect_round_trip(l, ctx);
  }
  {
    SCOPED_TRACE("GroupInfo");
    expect_round_trip(*t0.leader.group, ctx);
    GroupInfo g = *t0.leader.group;
    g.target = {third, -0.0};
    g.initial_distance = after_pi;
    g.remaining_distance = tiny;
    g.energy = 1e-300;
    g.cruise_speed = 0.08;
    g.leader_twist = {-third, huge};
    g.centroid = {0.1, 0.2};
    g.hull_radius = 0.30000000000000004;
    g.decision_epoch = ~std::uint64_t{0};
    g.hull.clear();
    for (std::size_t i = 0; i < kMaxHullPostures; ++i)  // exactly the bound
      g.hull.push_back({t0.troop[i % t0.troop.size()].id,
                        {third * static_cast<double>(i), -tiny, after_pi / (1.0 + i)}});
    g.claim.entries.clear();
    for (std::size_t i = 0; i < kMaxClaimEntries; ++i)  // exactly the bounds
      g.claim.entries.push_back(
          {i, i + 1 + ~std::uint64_t{0} / 2,
           octagon_around({{third * static_cast<double>(i), -tiny}}, after_pi)});
    ASSERT_EQ(g.claim.entries.front().region.size(), kMaxClaimVertices);
    g.commit = g.claim;
    g.commit.entries.back().to = ~std::uint64_t{0};  // a committed entry holds for good
    g.intent = g.commit;
    g.intent.entries.front().region = octagon_around({{-tiny, third}}, 0.05);
    g.intent_speed = tiny;
    expect_round_trip(g, ctx);
  }
  EXPECT_EQ(rejects.total(), 0u);
  // A corner that is not a point is refused (a via off is not looked at).
  LocalInfo l = *t0.leader.local;
  l.mode = TroopMode::unification;
  Assignment a;
  a.robot = t0.troop[1].id;
  a.via = Vec2(0.1, 0.2);
  l.assignments = {a};
  msg::LocalInfo m = to_msg(l);
  m.assignments()[0].via_x(kNaN);
  EXPECT_FALSE(from_msg(m, ctx));
  m.assignments()[0].has_via(false);
  const auto off = from_msg(m, ctx);
  ASSERT_TRUE(off);
  ASSERT_EQ(off->assignments.size(), 1u);
  EXPECT_FALSE(off->assignments[0].via) << "via_x/via_y read with has_via off";
  EXPECT_EQ(rejects.total(), 1u);
}

TEST(WireValidation, StandingRobotsThatAreNoPointsOrTooManyAreRefused) {
  const Scenario s = load_scenario_file(one_troop_path());
  const Tick0 t0 = tick0(s);
  RejectCounter rejects;
  const WireContext ctx = wire_context(s, &rejects);
  LocalInfo l = *t0.leader.local;
  l.standing = {{0.1, 0.2}, {0.3, 0.4}};
  const msg::LocalInfo good = to_msg(l);
  ASSERT_TRUE(from_msg(through_cdr(good), ctx));
  msg::LocalInfo m = good;
  m.standing()[1].y(kNaN);
  EXPECT_FALSE(from_msg(through_cdr(m), ctx)) << "a standing robot at NaN";
  m = good;
  m.standing().resize(kMaxStanding + 1);
  EXPECT_FALSE(from_msg(m, ctx)) << "more standing robots than the bound";
  EXPECT_EQ(rejects.total(), 2u);
}

TEST(WireValidation, ABadClaimIsRefused) {
  const Scenario s = load_scenario_file(one_troop_path());
  const Tick0 t0 = tick0(s);
  RejectCounter rejects;
  const WireContext ctx = wire_context(s, &rejects);
  GroupInfo g = *t0.leader.group;
  g.claim.entries = {{5, 10, octagon_around({{0, 0}}, 0.1)}};
  const msg::GroupInfo good = to_msg(g);
  ASSERT_TRUE(from_msg(good, ctx));
  const auto refused = [&](const msg::GroupInfo& m, const char* why) {
    EXPECT_FALSE(from_msg(through_cdr(m), ctx)) << why;
  };
  msg::GroupInfo m = good;
  m.claim()[0].to_tick(5);
  refused(m, "an entry that ends as it begins");
  m = good;
  std::reverse(m.claim()[0].region().begin(), m.claim()[0].region().end());
  refused(m, "a clockwise region");
  m = good;
  m.claim()[0].region()[3].x(kNaN);
  refused(m, "a non-finite vertex");
  m = good;
  m.claim()[0].region().resize(2);
  refused(m, "a region of two points");
  m = good;
  m.claim()[0].region()[2] = m.claim()[0].region()[6];
  refused(m, "a region that is not convex");
  m = good;
  m.claim()[0].region().push_back(m.claim()[0].region()[0]);
  refused(m, "nine vertices");
  m = good;
  for (int i = 0; i < 24; ++i) m.claim().push_back(m.claim()[0]);
  refused(m, "25 entries");
  // The committed claim and the intent are read by the same rules.
  m = good;
  m.commit() = m.claim();
  m.intent() = m.claim();
  ASSERT_TRUE(from_msg(through_cdr(m), ctx));
  m.commit()[0].region().resize(2);
  refused(m, "a committed region of two points");
  m.commit() = m.claim();
  m.intent()[0].from_tick(11);
  refused(m, "an intent entry that ends before it begins");
  EXPECT_EQ(rejects.total(), 9u);
}

TEST(WireValidation, ArbitrationRoundTripsAndBadOnesAreRejected) {
  const Scenario s = load_scenario_file(std::string(SHOAL_SOURCE_DIR) + "/scenarios/four-way.yaml");
  RejectCounter rejects;
  const WireContext ctx = wire_context(s, &rejects);
  Arbitration a;
  a.cluster = 1;
  a.tick = 40;
  a.epoch = 41;
  a.priority = 2;
  a.active = 4;
  a.standby = {1, 3};
  a.follows = true;
  const auto back = from_msg(to_msg(a, 57), ctx);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->stamp, 57u);
  EXPECT_EQ(back->arbitration, a);
  EXPECT_EQ(back->decided_by, 0u);  // the coordinator's
  Arbitration none = a;             // no active troop (the rest arrived, say)
  none.active = 0;
  EXPECT_TRUE(from_msg(to_msg(none, 40), ctx).has_value());
  EXPECT_EQ(rejects.total(), 0u);
  const auto fallback = from_msg(to_msg(a, 57, 3), ctx);  // troop 3's leader published it
  ASSERT_TRUE(fallback.has_value());
  EXPECT_EQ(fallback->decided_by, 3u);
  const std::uint64_t unknown = rejects.by_cause()["arbitration: unknown troop id"];
  EXPECT_FALSE(from_msg(to_msg(a, 57, 12), ctx).has_value());  // no troop 12
  EXPECT_EQ(rejects.by_cause()["arbitration: unknown troop id"], unknown + 1);

  const auto rejected = [&](Arbitration bad, Tick stamp, const std::string& cause) {
    const std::uint64_t before = rejects.by_cause()["arbitration: " + cause];
    EXPECT_FALSE(from_msg(to_msg(bad, stamp), ctx).has_value()) << cause;
    EXPECT_EQ(rejects.by_cause()["arbitration: " + cause], before + 1) << cause;
  };
  Arbitration bad = a;
  bad.priority = 9;
  rejected(bad, 57, "unknown troop id");
  bad = a;
  bad.standby = {1, 7};
  rejected(bad, 57, "unknown troop id");
  bad = a;
  bad.active = bad.priority;
  rejected(bad, 57, "priority troop also active");
  bad = a;
  bad.standby = {1, 2};
  rejected(bad, 57, "a troop twice in one arbitration");
  bad = a;
  bad.epoch = 7;
  rejected(bad, 57, "epoch is not tick + 1");
  rejected(a, 39, "stamp before the tick it was taken");
  bad = a;
  bad.standby.assign(wire::kMaxStandby + 1, 1);
  rejected(bad, 57, "standby longer than its bound");
}

// A coordinator's mark counts its answers; a count no run can have is refused
// (leaders would wait on answers that never come).
TEST(WireValidation, ACoordinatorMarkCountsAtMostOneAnswerPerCluster) {
  const Scenario s = load_scenario_file(std::string(SHOAL_SOURCE_DIR) + "/scenarios/four-way.yaml");
  RejectCounter rejects;
  const WireContext ctx = wire_context(s, &rejects);
  msg::CoordinatorTick m;
  m.stamp(57);
  m.arbitrations(1);
  const auto mark = from_msg(m, ctx);
  ASSERT_TRUE(mark);
  EXPECT_EQ(mark->stamp, 57u);
  EXPECT_EQ(mark->answers, 1u);
  m.arbitrations(s.troops.size() + 1);  // more clusters than troops
  EXPECT_FALSE(from_msg(m, ctx));
  m.arbitrations(4000000000u);
  EXPECT_FALSE(from_msg(m, ctx));
  EXPECT_EQ(rejects.by_cause()["coordinator_tick: more answers than clusters can be"], 2u);
}

// The echo a successor takes over (docs/method.md "Succession"): the plan's
// speed and spot, and every cluster's order with its ticks.
TEST(WireValidation, EchoedClusterOrdersRoundTripAndBadOnesAreRefused) {
  const Scenario s = load_scenario_file(std::string(SHOAL_SOURCE_DIR) + "/scenarios/four-way.yaml");
  RejectCounter rejects;
  const WireContext ctx = wire_context(s, &rejects);
  GroupInfo g;
  g.troop = 3;
  g.leader = 301;
  g.tick = 500;
  g.plan_rank = 2;
  g.plan_option = PlanOption::make_way;
  g.plan_against = 1;
  g.plan_speed_cap = 0.08;
  g.plan_spot = {0.25, -1.5};
  g.orders = {{1, 10, 499, {1, 3, 2}}, {4, 100, 100, {4}}};
  const auto back = from_msg(through_cdr(to_msg(g)), ctx);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->orders, g.orders);
  EXPECT_EQ(back->plan_spot, g.plan_spot);
  EXPECT_EQ(back->plan_speed_cap, g.plan_speed_cap);
  EXPECT_EQ(rejects.total(), 0u);

  const msg::GroupInfo good = to_msg(g);
  const auto refused = [&](const msg::GroupInfo& m, const std::string& cause) {
    const std::uint64_t before = rejects.by_cause()["group_info: " + cause];
    EXPECT_FALSE(from_msg(through_cdr(m), ctx)) << cause;
    EXPECT_EQ(rejects.by_cause()["group_info: " + cause], before + 1) << cause;
  };
  msg::GroupInfo m = good;
  m.order_troops()[3] = 2;
  refused(m, "a troop in two cluster orders, or twice in one");
  m = good;
  m.orders()[1].size(2);
  refused(m, "a cluster order empty or past order_troops");
  m = good;
  m.orders()[1].size(0);
  refused(m, "a cluster order empty or past order_troops");
  m = good;
  m.order_troops().push_back(2);
  refused(m, "order_troops not all in a cluster order");
  m = good;
  m.orders()[0].last_conflict(501);
  refused(m, "a cluster order's ticks out of order");
  m = good;
  m.orders()[0].formed(500);
  refused(m, "a cluster order's ticks out of order");
  m = good;
  m.order_troops()[0] = 9;
  refused(m, "unknown troop id");
  m = good;
  m.plan_spot().y(kNaN);
  refused(m, "non-finite plan_spot");
  m = good;
  m.orders().resize(wire::kMaxOrders + 1);
  EXPECT_FALSE(from_msg(m, ctx)) << "more cluster orders than the bound";
  // A sender past the bounds cuts the echo short rather than sending what no
  // reader takes.
  GroupInfo many = g;
  many.orders.assign(wire::kMaxOrders + 3, {1, 10, 499, {1}});
  EXPECT_EQ(to_msg(many).orders().size(), wire::kMaxOrders);
  many.orders = {{1, 10, 499, {1, 2}},
                 {3, 10, 499, std::vector<TroopId>(wire::kMaxClusterSize, 3)}};
  EXPECT_EQ(to_msg(many).orders().size(), 1u);
  EXPECT_EQ(to_msg(many).order_troops().size(), 2u);
}

// --- run protocol -------------------------------------------------------------

TEST(RunProtocol, ScenarioTextRoundTrip) {
  const std::string text = read_text_file(one_troop_path());
  const Scenario direct = parse_scenario(text, one_troop_path());
  for (const run::Mode mode : {run::Mode::lockstep, run::Mode::realtime}) {
    const msg::ScenarioText m = run::make_scenario_text("one-troop", text, mode, 12.5, "run-7");
    const run::ReceivedScenario r = run::from_msg(through_cdr(m));
    EXPECT_EQ(r.text, text);
    EXPECT_EQ(r.hash, fnv1a64_hex(text));
    EXPECT_EQ(r.run_id, "run-7");
    EXPECT_EQ(r.mode, mode);
    EXPECT_BITS(r.rate_hz, 12.5);
    EXPECT_EQ(r.scenario.name, "one-troop");
    EXPECT_BITS(r.scenario.dt, direct.dt);
    EXPECT_EQ(r.scenario.domain, direct.domain);
    ASSERT_EQ(r.scenario.troops.size(), 1u);
    EXPECT_EQ(r.scenario.troops[0].robots, direct.troops[0].robots);
    expect_bits(r.scenario.troops[0].target, direct.troops[0].target);
    EXPECT_BITS(r.scenario.troops[0].cruise_speed, direct.troops[0].cruise_speed);
  }
}

TEST(RunProtocol, TamperedTextThrows) {
  const std::string text = read_text_file(one_troop_path());
  const msg::ScenarioText good =
      run::make_scenario_text("one-troop", text, run::Mode::lockstep, 20, "run-1");
  ASSERT_NO_THROW(run::from_msg(good));

  // A change that leaves a valid scenario: only the hash can catch it.
  std::string tampered = text;
  const auto at = tampered.find("cruise_speed: 0.08");
  ASSERT_NE(at, std::string::npos);
  tampered.replace(at, 18, "cruise_speed: 0.09");
  ASSERT_NO_THROW(parse_scenario(tampered, "tampered"));
  msg::ScenarioText m = good;
  m.text(tampered);
  EXPECT_THROW(run::from_msg(m), std::runtime_error);
  EXPECT_THROW(run::from_msg(through_cdr(m)), std::runtime_error);

  // The right text under another hash.
  m = good;
  m.hash(fnv1a64_hex(text + " "));
  EXPECT_THROW(run::from_msg(m), std::runtime_error);

  // An unknown mode, with text and hash intact.
  m = good;
  m.mode(2);
  EXPECT_THROW(run::from_msg(m), std::runtime_error);

  // A run id that is a partition pattern: joined, it would hear every run.
  for (const char* id : {"*", "a/b", "run[1]", ""}) {
    m = good;
    m.run_id(id);
    EXPECT_THROW(run::from_msg(m), std::runtime_error) << "run id '" << id << "'";
  }

  // A text that matches its hash but is no valid scenario.
  const std::string invalid = "name: broken\ndt: -1\ntroops: []\n";
  EXPECT_THROW(
      run::from_msg(run::make_scenario_text("broken", invalid, run::Mode::lockstep, 20, "run-1")),
      ScenarioInvalid);
}

TEST(RunProtocol, OversizedTextIsRefused) {
  // A valid scenario padded with a YAML comment to one character beyond the
  // bound of ScenarioText::text (60000). fixed_string would cut it silently,
  // so the sender refuses it, with the sizes in the message (and the loader
  // refuses such a file before it gets there: the two bounds are one).
  std::string text = read_text_file(one_troop_path());
  text += "# ";
  text.append(60001 - text.size() - 1, 'x');
  text += "\n";
  ASSERT_EQ(text.size(), 60001u);
  EXPECT_THROW(parse_scenario(text, "padded"), ScenarioInvalid);
  try {
    run::make_scenario_text("padded", text, run::Mode::lockstep, 20, "run-1");
    ADD_FAILURE() << "an oversized text was accepted";
  } catch (const std::length_error& e) {
    EXPECT_NE(std::string(e.what()).find("60001"), std::string::npos) << e.what();
  }
  EXPECT_THROW(
      run::make_scenario_text("ok", "name: x\n", run::Mode::lockstep, 20, std::string(65, 'r')),
      std::length_error);
}

}  // namespace
}  // namespace shoal
