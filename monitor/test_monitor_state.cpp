// MonitorState driven by a clock of the test's own: what `shoal monitor`
// makes of discovery and samples, without DDS.
#include <gtest/gtest.h>

#include "monitor_state.h"

namespace {

using shoal::monitor::MonitorState;
using shoal::monitor::role_of;
using shoal::monitor::RunView;
using shoal::monitor::split_partition;

const RunView& only_run(const shoal::monitor::Snapshot& s) {
  EXPECT_EQ(s.runs.size(), 1u);
  return s.runs.front();
}

TEST(MonitorPartition, SplitsARunsPartitionsAndRefusesOthers) {
  const auto p = split_partition("shoal/r1/troop/2");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->run, "r1");
  EXPECT_EQ(p->part, "troop/2");
  EXPECT_EQ(split_partition("shoal/r1/global")->part, "global");
  EXPECT_FALSE(split_partition("shoal/*/run"));  // a reader's pattern
  EXPECT_FALSE(split_partition("rt/chatter"));
  EXPECT_FALSE(split_partition("shoal/"));
  EXPECT_FALSE(split_partition("shoal/r1/"));
}

TEST(MonitorRole, ReadsTheRoleAndWhatItIsOfFromTheName) {
  EXPECT_EQ(role_of("shoal-sim").role, "sim");
  EXPECT_EQ(role_of("shoal-agent robot 4").role, "agent");
  EXPECT_EQ(role_of("shoal-agent robot 4").of, "robot 4");
  EXPECT_EQ(role_of("shoal-agent-4").of, "4");
  EXPECT_EQ(role_of("talker").role, "");
}

TEST(MonitorRole, ThePidIsTheProcesssLastNumber) {
  EXPECT_EQ(shoal::monitor::pid_of("shoal-sim:4321"), "4321");
  EXPECT_EQ(shoal::monitor::pid_of("4321"), "4321");
  EXPECT_EQ(shoal::monitor::pid_of("talker"), "");
  EXPECT_EQ(shoal::monitor::pid_of(""), "");
}

TEST(MonitorRates, CountTheSamplesOfTheLastWindowPerTopicAndPartition) {
  MonitorState s(42, "", 1.0);
  s.writer("w1", "p1", "shoal/robot_state", {"shoal/r/troop/1"});
  s.writer("w2", "p1", "shoal/robot_state", {"shoal/r/troop/2"});
  s.reading("shoal/robot_state", "shoal/r/troop/1");
  s.reading("shoal/robot_state", "shoal/r/troop/2");
  // 20 Hz x 3 robots in troop 1, 20 Hz x 2 in troop 2, for 3 s.
  for (int k = 0; k < 60; ++k) {
    for (int i = 0; i < 3; ++i) s.sample("shoal/robot_state", "shoal/r/troop/1", k * 0.05);
    for (int i = 0; i < 2; ++i) s.sample("shoal/robot_state", "shoal/r/troop/2", k * 0.05);
  }
  const RunView r = only_run(s.snapshot(2.96));
  ASSERT_EQ(r.topics.size(), 2u);
  EXPECT_EQ(r.topics[0].partition, "shoal/r/troop/1");
  EXPECT_EQ(r.topics[0].writers, 1u);
  EXPECT_DOUBLE_EQ(r.topics[0].rate_hz, 60.0);  // ticks 40..59: (1.96, 2.96]
  EXPECT_DOUBLE_EQ(r.topics[1].rate_hz, 40.0);
  EXPECT_EQ(r.topics[0].total, 180u);
  // A second on, nothing came: 0 Hz, the total stays.
  const RunView later = only_run(s.snapshot(4.0));
  EXPECT_DOUBLE_EQ(later.topics[0].rate_hz, 0.0);
  EXPECT_EQ(later.topics[0].total, 180u);
}

TEST(MonitorRates, AWriterGoneStaysListedWithNoWriters) {
  MonitorState s(42, "", 1.0);
  s.writer("w1", "p1", "shoal/wheel_command", {"shoal/r/actuation"});
  EXPECT_EQ(only_run(s.snapshot(0)).topics[0].writers, 1u);
  s.writer_gone("w1");
  EXPECT_EQ(only_run(s.snapshot(0)).topics[0].writers, 0u);
}

TEST(MonitorLatency, PairsEachCommandWithTheStateOfItsTick) {
  MonitorState s(42, "", 1.0);
  for (int k = 0; k < 10; ++k) {
    const double t = k * 0.05;
    s.robot_state("r", 1, 4, k, false, false, t);
    s.wheel_command("r", 4, k, t + 0.001 * (k + 1));  // 1 ms .. 10 ms
  }
  s.wheel_command("r", 4, 99, 0.5);  // answers no state heard: no sample
  s.wheel_command("r", 5, 3, 0.5);   // a robot never heard: no sample
  const auto l = only_run(s.snapshot(0.6)).latency;
  EXPECT_EQ(l.samples, 10u);
  EXPECT_NEAR(l.median_us, 6000, 1e-6);  // nearest rank: the 6th of 10
  EXPECT_NEAR(l.p99_us, 10000, 1e-6);
  EXPECT_NEAR(l.max_us, 10000, 1e-6);
}

TEST(MonitorTroops, ShowTheLeadersViewAndTheRobotsArrived) {
  MonitorState s(42, "", 1.0);
  s.scenario("r", "four-way", "realtime", 20, {{1, 3}, {2, 2}});
  s.run_status("r", 100, 1, 5.0);
  s.robot_state("r", 1, 1, 100, true, false, 5.0);
  s.robot_state("r", 1, 2, 100, false, false, 5.0);
  s.robot_state("r", 2, 4, 99, false, true, 5.0);
  s.group_info("r", 1, 1, "maintenance", 2);
  s.local_info("r", 1, 1, "bifurcation", false, "split");
  s.group_info("r", 2, 5, "maintenance", 1);
  s.arbitration("r", 1, 2, 1, {});
  const RunView r = only_run(s.snapshot(5.0));
  EXPECT_EQ(r.phase, "running");
  EXPECT_EQ(r.tick, 100u);
  EXPECT_EQ(r.scenario, "four-way");
  ASSERT_EQ(r.troops.size(), 2u);
  EXPECT_EQ(r.troops[0].robots, 3u);
  EXPECT_EQ(r.troops[0].arrived, 1u);
  EXPECT_EQ(r.troops[0].mode, "bifurcation");  // the leader's LocalInfo, not GroupInfo's
  EXPECT_EQ(r.troops[0].maneuver, "split");
  EXPECT_EQ(r.troops[0].rank, 2u);
  EXPECT_EQ(r.troops[0].cluster_role, "active");
  EXPECT_EQ(r.troops[1].cluster_role, "priority");
  EXPECT_EQ(r.troops[1].lost, 1u);
  EXPECT_EQ(r.troops[1].leader, 5u);
  EXPECT_EQ(r.troops[1].tick, 99u);
  EXPECT_EQ(s.started_runs().count("r"), 1u);
}

TEST(MonitorTroops, WithoutAScenarioCountTheRobotsHeard) {
  MonitorState s(42, "", 1.0);
  s.robot_state("r", 3, 7, 1, false, false, 0);
  s.robot_state("r", 3, 8, 1, false, false, 0);
  EXPECT_EQ(only_run(s.snapshot(0)).troops[0].robots, 2u);
}

TEST(MonitorRuns, ToldOneRunItKeepsNoOther) {
  MonitorState s(42, "mine", 1.0);
  s.run_status("theirs", 5, 1, 0);
  s.writer("w", "p", "shoal/robot_state", {"shoal/theirs/troop/1"});
  s.run_status("mine", 3, 0, 0);
  const auto snap = s.snapshot(0);
  ASSERT_EQ(snap.runs.size(), 1u);
  EXPECT_EQ(snap.runs[0].run, "mine");
  EXPECT_EQ(snap.runs[0].phase, "waiting");
  EXPECT_TRUE(s.started_runs().empty());  // waiting is not started
}

TEST(MonitorRuns, TheWindowSaysWhichTicksItSaw) {
  MonitorState s(42, "", 1.0);
  for (int k = 0; k < 40; ++k) s.run_status("r", k, 1, k * 0.05);
  const RunView r = only_run(s.snapshot(1.96));
  EXPECT_EQ(r.window_first_tick, 20u);
  EXPECT_EQ(r.window_last_tick, 39u);
  EXPECT_EQ(r.window_ticks, 20u);
  EXPECT_DOUBLE_EQ(r.tick_rate_hz, 20.0);
}

TEST(MonitorParticipants, KeepHostUserAndProcessFromTheProperties) {
  MonitorState s(42, "", 1.0);
  EXPECT_FALSE(s.saw_shoal());
  s.participant("01.02", "talker", {});
  EXPECT_FALSE(s.saw_shoal());  // not Shoal's
  s.participant("01.03", "shoal-agent robot 4",
                {{"fastdds.physical_data.host", "h1"},
                 {"fastdds.physical_data.user", "u"},
                 {"fastdds.physical_data.process", "shoal-agent:1234"}});
  s.writer("w", "01.03", "shoal/wheel_command", {"shoal/r/actuation"});
  EXPECT_TRUE(s.saw_shoal());
  const auto snap = s.snapshot(0);
  ASSERT_EQ(snap.participants.size(), 2u);
  const auto& p = snap.participants[1];
  EXPECT_EQ(p.role, "agent");
  EXPECT_EQ(p.of, "robot 4");
  EXPECT_EQ(p.host, "h1");
  EXPECT_EQ(p.process, "shoal-agent:1234");
  EXPECT_EQ(p.pid, "1234");
  EXPECT_EQ(p.runs.count("r"), 1u);
  s.participant_gone("01.03");
  EXPECT_EQ(s.snapshot(0).participants.size(), 1u);
  EXPECT_TRUE(s.saw_shoal());  // a run that has ended was still seen
}

}  // namespace
