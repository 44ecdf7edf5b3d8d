// Partition isolation over real Fast DDS (docs/architecture.md "Topics and QoS"): a
// troop's partition is its local network, shoal/<run>/global is the leaders'
// network, the simulator's wildcard subscriber shoal/<run>/troop/* hears every
// troop of its run, and another run's partitions are another world.
// Every absence is checked beside a control reader that does receive the same
// publication, so "nothing arrived" cannot mean "discovery was slow".
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <set>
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

// How long a control reader may take to hear a publication, and how much
// longer an isolated reader is given to (wrongly) hear it.
constexpr auto kArrival = 3000ms;
constexpr auto kSilence = 500ms;

msg::RobotState state_msg(RobotId robot, TroopId troop, Tick tick) {
  RobotState s;
  s.id = robot;
  s.troop = troop;
  s.tick = tick;
  s.pose = {0.1 * robot, -0.2, 0.3};
  s.rays.fill(0.1);
  return to_msg(s);
}

msg::LocalInfo local_msg(TroopId troop, RobotId leader, Tick tick) {
  LocalInfo l;
  l.troop = troop;
  l.leader = leader;
  l.tick = tick;
  l.leader_pose = {1.0 * troop, 2.0, 0.5};
  return to_msg(l);
}

std::set<std::uint32_t> troops_of(const std::vector<msg::LocalInfo>& v) {
  std::set<std::uint32_t> out;
  for (const auto& m : v) out.insert(m.troop_id());
  return out;
}

TEST(Partitions, TroopReaderHearsNothingFromAnotherTroop) {
  Probe<msg::RobotState> isolated, control;
  Participant sub(options("partitions-sub"));
  Participant pub(options("partitions-pub"));
  isolated.open(sub, topics::kRobotState, kParts.troop(1), "state_reader");
  control.open(sub, topics::kRobotState, kParts.troop(2), "state_reader");

  auto troop2 = pub.writer<msg::RobotState>(topics::kRobotState, kParts.troop(2), "state_writer");
  constexpr std::size_t kSent = 5;
  for (Tick k = 0; k < kSent; ++k) ASSERT_TRUE(troop2->write(state_msg(10, 2, k)));

  ASSERT_TRUE(wait_for([&] { return control.drain() >= kSent; }, kArrival))
      << "the control reader in shoal/troop/2 got " << control.got.size() << " of " << kSent;
  EXPECT_FALSE(wait_for([&] { return isolated.drain() > 0; }, kSilence))
      << "a reader in shoal/troop/1 received a RobotState published in shoal/troop/2";
  EXPECT_EQ(isolated.matched_writers(), 0);
  EXPECT_EQ(control.matched_writers(), 1);
  for (const auto& m : control.got) EXPECT_EQ(m.troop_id(), 2u);

  // The isolated reader is alive: a writer in its own partition reaches it,
  // and that sample in turn stays out of shoal/troop/2.
  auto troop1 = pub.writer<msg::RobotState>(topics::kRobotState, kParts.troop(1), "state_writer");
  ASSERT_TRUE(troop1->write(state_msg(1, 1, 100)));
  ASSERT_TRUE(wait_for([&] { return isolated.drain() >= 1; }, kArrival));
  EXPECT_FALSE(wait_for(
      [&] {
        const std::size_t mine = isolated.drain();
        return control.drain() > kSent || mine > 1;
      },
      kSilence));
  ASSERT_EQ(isolated.got.size(), 1u);
  EXPECT_EQ(isolated.got[0].robot_id(), 1u);
  EXPECT_EQ(isolated.got[0].troop_id(), 1u);
  EXPECT_EQ(isolated.got[0].tick(), 100u);
  EXPECT_EQ(control.got.size(), kSent);
}

// Two runs on one domain: the same troop of another run is another partition,
// and every run's control partition is heard by the pattern that a process
// told no run reads its Scenario from.
TEST(Partitions, AnotherRunsTroopIsNotHeardAndEveryRunsControlIs) {
  const topics::RunPartitions other("other-run");
  Probe<msg::RobotState> isolated, control;
  Probe<msg::ScenarioText> every_run;
  Participant sub(options("partitions-sub"));
  Participant pub(options("partitions-pub"));
  isolated.open(sub, topics::kRobotState, kParts.troop(1), "state_reader");
  control.open(sub, topics::kRobotState, other.troop(1), "state_reader");
  every_run.open(sub, topics::kScenario, topics::kEveryRunControl, "run_reader");

  auto theirs = pub.writer<msg::RobotState>(topics::kRobotState, other.troop(1), "state_writer");
  constexpr std::size_t kSent = 5;
  for (Tick k = 0; k < kSent; ++k) ASSERT_TRUE(theirs->write(state_msg(1, 1, k)));
  ASSERT_TRUE(wait_for([&] { return control.drain() >= kSent; }, kArrival))
      << "the control reader in " << other.troop(1) << " got " << control.got.size();
  EXPECT_FALSE(wait_for([&] { return isolated.drain() > 0; }, kSilence))
      << "a reader in " << kParts.troop(1) << " heard troop 1 of another run";
  EXPECT_EQ(isolated.matched_writers(), 0);

  // Scenario is keyed by run: the pattern's reader keeps each run's.
  auto mine = pub.writer<msg::ScenarioText>(topics::kScenario, kParts.control(), "run_writer");
  auto yours = pub.writer<msg::ScenarioText>(topics::kScenario, other.control(), "run_writer");
  ASSERT_TRUE(
      mine->write(run::make_scenario_text("a", "name: a", run::Mode::lockstep, 20, "test-run")));
  ASSERT_TRUE(
      yours->write(run::make_scenario_text("b", "name: b", run::Mode::lockstep, 20, "other-run")));
  ASSERT_TRUE(wait_for([&] { return every_run.drain() >= 2; }, kArrival))
      << "the reader of " << topics::kEveryRunControl << " got " << every_run.got.size();
  std::set<std::string> runs;
  for (const auto& m : every_run.got) runs.insert(m.run_id().to_string());
  EXPECT_EQ(runs, (std::set<std::string>{"test-run", "other-run"}));
}

TEST(Partitions, LeaderGroupInfoReachesGlobalAndNotTheTroop) {
  // The leader's GroupInfo at tick 0, from a real TroopBrain on the World's
  // initial states of scenarios/one-troop.yaml.
  const Scenario s =
      load_scenario_file(std::string(SHOAL_SOURCE_DIR) + "/scenarios/one-troop.yaml");
  const World world = World::from_scenario(s);
  TroopBrain leader(s, s.troops.at(0).robots.front());
  Observation obs;
  obs.tick = world.tick();
  for (RobotId id : leader.troop_robots())
    obs.troop.push_back(world.states().at(world.index_of(id)));
  ASSERT_TRUE(leader.needs(obs.tick, obs.troop).leads);
  const Decision d = leader.step(obs);
  ASSERT_TRUE(d.group.has_value()) << "the leader published no GroupInfo";
  ASSERT_FALSE(d.group->hull.empty());

  Probe<msg::GroupInfo> global, troop1;
  Participant sub(options("group-sub"));
  Participant pub(options("group-pub"));
  global.open(sub, topics::kGroupInfo, kParts.global(), "info_reader");
  troop1.open(sub, topics::kGroupInfo, kParts.troop(1), "info_reader");
  // As the agent does (agents/agent_node.cpp): shoal/group_info in shoal/global.
  auto out = pub.writer<msg::GroupInfo>(topics::kGroupInfo, kParts.global(), "info_writer");
  ASSERT_TRUE(out->write(to_msg(*d.group)));

  ASSERT_TRUE(wait_for([&] { return global.drain() >= 1; }, kArrival))
      << "the leaders' network did not receive the GroupInfo";
  EXPECT_FALSE(wait_for([&] { return troop1.drain() > 0; }, kSilence))
      << "a GroupInfo reader in shoal/troop/1 received the leader's GroupInfo";
  EXPECT_EQ(troop1.matched_writers(), 0);
  ASSERT_EQ(global.got.size(), 1u);

  // What arrived is that GroupInfo, and it passes the boundary checks.
  RejectCounter rejects;
  const WireContext ctx = wire_context(s, &rejects);
  const auto g = from_msg(global.got[0], ctx);
  ASSERT_TRUE(g.has_value());
  EXPECT_EQ(rejects.total(), 0u);
  EXPECT_EQ(g->troop, 1u);
  EXPECT_EQ(g->leader, s.troops[0].robots.front());
  EXPECT_EQ(g->tick, 0u);
  EXPECT_EQ(g->size, s.troops[0].robots.size());
  EXPECT_EQ(g->leader_pose, d.group->leader_pose);
  ASSERT_EQ(g->hull.size(), d.group->hull.size());
  for (std::size_t i = 0; i < g->hull.size(); ++i) {
    EXPECT_EQ(g->hull[i].robot, d.group->hull[i].robot);
    EXPECT_EQ(g->hull[i].pose, d.group->hull[i].pose);
  }
}

TEST(Partitions, WildcardSubscriberHearsEveryTroopButNotGlobal) {
  Probe<msg::LocalInfo> any_troop, global;
  Participant sub(options("wildcard-sub"));
  Participant pub(options("wildcard-pub"));
  // The simulator's LocalInfo subscriber (simulator/sim_node.cpp).
  any_troop.open(sub, topics::kLocalInfo, kParts.any_troop(), "info_reader");
  global.open(sub, topics::kLocalInfo, kParts.global(), "info_reader");

  auto troop1 = pub.writer<msg::LocalInfo>(topics::kLocalInfo, kParts.troop(1), "info_writer");
  auto troop2 = pub.writer<msg::LocalInfo>(topics::kLocalInfo, kParts.troop(2), "info_writer");
  auto in_global = pub.writer<msg::LocalInfo>(topics::kLocalInfo, kParts.global(), "info_writer");
  constexpr TroopId kGlobalMark = 77;  // troop id of the sample published in shoal/global
  ASSERT_TRUE(troop1->write(local_msg(1, 1, 0)));
  ASSERT_TRUE(troop2->write(local_msg(2, 8, 0)));
  ASSERT_TRUE(in_global->write(local_msg(kGlobalMark, 50, 0)));

  ASSERT_TRUE(wait_for(
      [&] {
        const std::size_t troops = any_troop.drain();
        return global.drain() >= 1 && troops >= 2;
      },
      kArrival))
      << "wildcard reader got " << any_troop.got.size() << " of 2, control got "
      << global.got.size() << " of 1";
  EXPECT_FALSE(wait_for([&] { return any_troop.drain() > 2; }, kSilence))
      << "the shoal/troop/* reader received a LocalInfo published in shoal/global";
  EXPECT_EQ(troops_of(any_troop.got), (std::set<std::uint32_t>{1, 2}));
  EXPECT_EQ(any_troop.got.size(), 2u);
  EXPECT_EQ(any_troop.matched_writers(), 2);
  EXPECT_EQ(troops_of(global.got), (std::set<std::uint32_t>{kGlobalMark}));
}

}  // namespace
}  // namespace shoal
