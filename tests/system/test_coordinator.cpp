// shoal-coordinator as a real process. It takes part in the start handshake,
// ranks the clusters of four-way (and of six-ring and eight-random,
// test_many_troops.cpp) from the leaders' GroupInfo over DDS, the leaders
// obey it, its orders are the very ones the leaders reach by themselves (the
// fallback), when it is killed the leaders go on with their own, and a
// leader frozen for a while (below the loss timeout) costs nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "coordinator_checks.h"
#include "run_support.h"

using shoal::test::shoal_run;
using shoal::test::source_path;

namespace {

using shoal::test::expect_all_arrived_safely;
using shoal::test::has_coordinator_process;
using shoal::test::without_decided_by;

TEST(Coordinator, ArbitratesFourWayAsTheLeadersDo) {
  const std::string file = source_path("scenarios/four-way.yaml");
  // One process per robot (12 agents), the coordinator its own process.
  const auto dds = shoal_run({file, "--quiet"});
  ASSERT_FALSE(dds.report.is_null()) << dds.output;
  EXPECT_TRUE(has_coordinator_process(dds.report));
  EXPECT_TRUE(dds.report["coordinator_lost_tick"].is_null());
  expect_all_arrived_safely(dds);
  const auto& arbs = dds.report["arbitrations"];
  ASSERT_FALSE(arbs.empty()) << dds.output;
  for (const auto& a : arbs) {
    EXPECT_EQ(a["decided_by"], "coordinator");
    // Well formed: every troop once, the priority troop neither active nor waiting.
    std::set<long> members;
    members.insert(a["priority"].get<long>());
    if (a["active"].get<long>() != 0) {
      EXPECT_TRUE(members.insert(a["active"].get<long>()).second) << a;
    }
    for (const auto& t : a["standby"]) EXPECT_TRUE(members.insert(t.get<long>()).second) << a;
    EXPECT_GE(members.size(), 2u) << a;
    EXPECT_EQ(a["epoch"].get<long>(), a["tick"].get<long>() + 1);
    EXPECT_GE(a["stamp"].get<long>(), a["tick"].get<long>());
  }
  // The first: troops 1 and 2, whose nominal claims meet first, ranked by f
  // (troop 1, the fastest, first); 3 and 4 join the cluster below them, in
  // the order they join (a newcomer never outranks troops moving on their plans).
  ASSERT_GE(arbs.size(), 3u) << arbs;
  EXPECT_EQ(arbs[0]["priority"], 1);
  EXPECT_EQ(arbs[0]["active"], 2);
  EXPECT_EQ(arbs[0]["standby"], nlohmann::json::array());
  EXPECT_EQ(arbs[2]["standby"], nlohmann::json::array({3, 4}));
  EXPECT_EQ(arbs[2]["epoch"], arbs[0]["epoch"]);  // one cluster, one order, grown

  // Each troop's plans, as its leader published them: the first ranked troop
  // goes on; a troop below it waits at some point, held by a higher one.
  bool waited = false;
  for (const auto& t : dds.report["troops"]) {
    ASSERT_FALSE(t["plans"].empty()) << t;
    for (const auto& p : t["plans"]) {
      if (p["rank"] == 1) {
        EXPECT_EQ(p["option"], "go_on") << t["id"] << p;
      }
      if (p["option"] == "wait") {
        waited = true;
        EXPECT_GT(p["rank"].get<long>(), 1) << t["id"] << p;
        EXPECT_NE(p["against"], 0) << t["id"] << p;
      }
    }
  }
  EXPECT_TRUE(waited);
  // The in-process runner hosts the same Arbiter: the same history, word for word.
  const auto hosted = shoal_run({file, "--in-process", "--quiet"});
  ASSERT_FALSE(hosted.report.is_null()) << hosted.output;
  EXPECT_EQ(hosted.report["arbitrations"], arbs);
  // The leaders run the same rule on the same samples: the same arbitrations.
  const auto in = shoal_run({file, "--in-process", "--no-coordinator", "--quiet"});
  ASSERT_FALSE(in.report.is_null()) << in.output;
  for (const auto& a : in.report["arbitrations"]) EXPECT_EQ(a["decided_by"], "fallback");
  EXPECT_EQ(without_decided_by(in.report["arbitrations"]), without_decided_by(arbs));
  // The robots move the same way whether a coordinator runs or not.
  EXPECT_EQ(shoal::test::recording_difference(in.dir, dds.dir), "");
  EXPECT_EQ(shoal::test::recording_difference(hosted.dir, dds.dir), "");
}

TEST(Coordinator, WithoutOneTheLeadersArbitrateAlone) {
  const std::string file = source_path("scenarios/four-way.yaml");
  const auto r = shoal_run({file, "--agent-per-troop", "--no-coordinator", "--quiet"});
  ASSERT_FALSE(r.report.is_null()) << r.output;
  EXPECT_FALSE(has_coordinator_process(r.report));
  expect_all_arrived_safely(r);
  // The leaders' own decisions, published for the record by each cluster's
  // first leader: the ones the in-process run records.
  const auto& arbs = r.report["arbitrations"];
  ASSERT_FALSE(arbs.empty());
  for (const auto& a : arbs) EXPECT_EQ(a["decided_by"], "fallback");
  const auto in = shoal_run({file, "--in-process", "--no-coordinator", "--quiet"});
  ASSERT_FALSE(in.report.is_null()) << in.output;
  EXPECT_EQ(in.report["arbitrations"], arbs);
}

TEST(Coordinator, KilledMidDecisionTheLeadersCarryItOn) {
  const std::string file = source_path("scenarios/four-way.yaml");
  // At 6 s of the run's clock (from tick 120 on, however loaded the machine):
  // past the cluster's first order (tick 84) and long before the cluster
  // dissolves (tick 1005 in-process).
  const auto r = shoal_run({file, "--agent-per-troop", "--kill", "coordinator@6", "--quiet"});
  ASSERT_FALSE(r.report.is_null()) << r.output;
  expect_all_arrived_safely(r);
  EXPECT_TRUE(r.report["summary"]["lost"].empty());  // no robot paid for it
  ASSERT_FALSE(r.report["coordinator_lost_tick"].is_null()) << r.output;
  const long lost = r.report["coordinator_lost_tick"].get<long>();
  const auto& arbs = r.report["arbitrations"];
  EXPECT_GE(lost, 120) << arbs;  // killed at 6 s of the run's clock, not before
  ASSERT_GE(arbs.size(), 2u) << arbs;
  // The first order: the coordinator's, then carried on by the fallback
  // under the same epoch once the coordinator is lost.
  EXPECT_EQ(arbs[0]["decided_by"], "coordinator") << arbs;
  const long first_epoch = arbs[0]["epoch"].get<long>();
  EXPECT_GT(lost, arbs[0]["stamp"].get<long>()) << arbs;
  bool handed_over = false;
  for (const auto& a : arbs) {
    const long stamp = a["stamp"].get<long>();
    if (stamp >= lost) {
      EXPECT_EQ(a["decided_by"], "fallback") << a << " lost at " << lost;
    }
    if (stamp + 1 < lost) {
      EXPECT_EQ(a["decided_by"], "coordinator") << a << " lost at " << lost;
    }
    if (a["decided_by"] == "fallback" && a["epoch"].get<long>() == first_epoch) handed_over = true;
    // Killed before that cluster dissolved: any later order is the fallback's.
    if (a["epoch"].get<long>() != first_epoch) {
      EXPECT_EQ(a["decided_by"], "fallback") << a;
    }
  }
  EXPECT_TRUE(handed_over) << arbs;
  // The robots move as they do with a coordinator throughout.
  const auto in = shoal_run({file, "--in-process", "--quiet"});
  ASSERT_FALSE(in.report.is_null()) << in.output;
  EXPECT_EQ(shoal::test::recording_difference(in.dir, r.dir), "")
      << "killed at tick " << lost << "; run folders " << r.dir << ", " << in.dir;
}

TEST(Coordinator, ALeaderStalledBelowTheLossTimeoutLosesNobody) {
  const std::string file = source_path("scenarios/four-way.yaml");
  // A 10 s loss timeout: a robot may be silent 10 s, a live coordinator 5 s.
  // Two troops' agents (their leaders among their robots) are frozen in turn
  // for 6 s while the cluster of all four is ranked (ticks 400-700): longer
  // than the coordinator's 5 s, 4 s short of a robot's loss however loaded
  // the machine. The coordinator's silence counts from when it could answer,
  // so waiting on a frozen leader does not make it look lost.
  const auto r = shoal_run({file, "--agent-per-troop", "--loss-timeout", "10", "--stall",
                            "101@20:6", "--stall", "301@30:6", "--quiet"});
  ASSERT_FALSE(r.report.is_null()) << r.output;
  expect_all_arrived_safely(r);
  EXPECT_TRUE(r.report["summary"]["lost"].empty()) << r.report["summary"];
  EXPECT_TRUE(r.report["coordinator_lost_tick"].is_null()) << r.report["coordinator_lost_tick"];
  for (const auto& a : r.report["arbitrations"]) EXPECT_EQ(a["decided_by"], "coordinator") << a;
  // Lockstep waits out a stall: the robots move as they do in-process.
  const auto in = shoal_run({file, "--in-process", "--quiet"});
  ASSERT_FALSE(in.report.is_null()) << in.output;
  EXPECT_EQ(shoal::test::recording_difference(in.dir, r.dir), "")
      << "recordings differ: " << r.dir << ", " << in.dir;
}

}  // namespace
