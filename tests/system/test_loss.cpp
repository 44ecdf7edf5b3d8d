// kill -9 of one follower's agent: the run ends, that robot is lost, the others arrive.
#include <gtest/gtest.h>

#include <cmath>

#include "epuck.h"
#include "run_support.h"

TEST(Loss, KillNineOfOneFollowerIsReportedLostAndTheOthersArrive) {
  const auto r = shoal::test::shoal_run({shoal::test::source_path("scenarios/one-troop.yaml"),
                                         "--kill", "4@1.0", "--loss-timeout", "2"});
  // A robot that did not arrive makes the run a failure, but not a crash.
  EXPECT_EQ(r.exit_code, 1) << r.output;
  ASSERT_FALSE(r.report.is_null()) << r.output;
  const auto& s = r.report["summary"];
  EXPECT_FALSE(s["all_arrived"].get<bool>());
  EXPECT_EQ(s["arrived"].get<int>(), 6);
  EXPECT_EQ(s["collisions"].get<int>(), 0);
  EXPECT_EQ(s["end"], "all_settled");
  ASSERT_EQ(s["lost"].size(), 1u);
  EXPECT_EQ(s["lost"][0]["id"].get<int>(), 4);
  const long lost_tick = s["lost"][0]["tick"].get<long>();
  EXPECT_GE(lost_tick, 20);  // killed at 1.0 s of the run's clock (tick 20), not before
  for (const auto& b : r.report["robots"]) {
    if (b["id"].get<int>() == 4) {
      EXPECT_TRUE(b["lost"].get<bool>());
      EXPECT_EQ(b["lost_tick"].get<long>(), lost_tick);
      EXPECT_FALSE(b["arrived"].get<bool>());
    } else {
      EXPECT_TRUE(b["arrived"].get<bool>()) << b.dump();
    }
  }
}

// --lose ROBOT@TICK: a loss at a tick of the run's clock, not the wall's, so a
// run with one is as reproducible as one without: over DDS (lockstep) and
// in-process, the same recording byte for byte and the same report.
namespace {

struct LosePair {
  shoal::test::RunResult dds, in;
};

LosePair run_both(const std::string& lose, const std::vector<std::string>& dds_flags = {}) {
  const std::string file = shoal::test::source_path("scenarios/four-way.yaml");
  std::vector<std::string> dds = {file, "--lose", lose};
  dds.insert(dds.end(), dds_flags.begin(), dds_flags.end());
  return {shoal::test::shoal_run(dds),
          shoal::test::shoal_run({file, "--lose", lose, "--in-process"})};
}

// The two runs are one: recording, report, and the loss at exactly its tick.
void expect_identical_with_loss_at(const LosePair& p, int robot, long tick) {
  using shoal::test::read_file;
  ASSERT_FALSE(p.dds.report.is_null()) << p.dds.output;
  ASSERT_FALSE(p.in.report.is_null()) << p.in.output;
  EXPECT_EQ(shoal::test::recording_difference(p.in.dir, p.dds.dir), "");
  EXPECT_EQ(shoal::test::report_difference(p.in.report, p.dds.report), "");
  for (const auto* r : {&p.dds, &p.in}) {
    // A robot that did not arrive makes the run a failure, not a crash (2, 3).
    EXPECT_EQ(r->exit_code, 1) << r->output;
    const auto& lost = r->report["summary"]["lost"];
    ASSERT_EQ(lost.size(), 1u) << lost.dump();
    EXPECT_EQ(lost[0]["id"].get<int>(), robot);
    EXPECT_EQ(lost[0]["tick"].get<long>(), tick);
    for (const auto& b : r->report["robots"])
      if (b["id"].get<int>() == robot) {
        EXPECT_TRUE(b["lost"].get<bool>());
        EXPECT_EQ(b["lost_tick"].get<long>(), tick);
        EXPECT_FALSE(b["arrived"].get<bool>());
      }
  }
}

}  // namespace

// The robots that are not lost all arrive, without a collision.
void expect_survivors_arrive(const shoal::test::RunResult& r) {
  const auto& s = r.report["summary"];
  EXPECT_EQ(s["arrived"].get<int>(), s["robots"].get<int>() - static_cast<int>(s["lost"].size()))
      << s.dump();
  EXPECT_EQ(s["collisions"].get<int>(), 0) << s.dump();
  EXPECT_EQ(s["end"], "all_settled") << s.dump();
}

// Troop 1's leader, at tick 200 (10 s): troop 1, the priority troop, is
// crossing while troop 3 goes round it. 102 takes over; 101 stays where it
// was lost, a wreck every leader routes round (it is in RunStatus, where it
// stands), and the 11 others arrive.
TEST(Loss, LosingALeaderAtATickIsTheSameOverDdsAsInProcess) {
  const auto p = run_both("101@200");  // one agent process per robot
  expect_identical_with_loss_at(p, 101, 200);
  for (const auto* r : {&p.dds, &p.in}) expect_survivors_arrive(*r);
}

// Troop 1's leader while troop 1 makes way for troop 3 (four-way's cluster
// of four; troop 1 ranks 2, and makes way from tick 306). Its successor 102
// takes the troop's rank and every cluster's order over from its
// predecessor's last GroupInfo: it published rank 0 at the loss, and without
// a coordinator its fallback, which had not seen the cluster form, ranked
// apart from the other leaders' (troop 3's leader lost at 300, when troop 3
// made way in an older order: 4 of 11 arrived, at the time limit). The
// successor's way, its make-way spot and its followers' ways go round the
// wreck (302, right behind its predecessor, once drove into it and stood).
TEST(Loss, ALeaderLostWhileItsTroopMakesWayIsGoneRoundByItsSuccessor) {
  const long loss = 310;
  const auto p = run_both("101@310", {"--agent-per-troop"});
  expect_identical_with_loss_at(p, 101, loss);
  // The rank and option troop 1 held when its leader was lost, and the rank
  // its successor held at the loss (plans are reported as they change).
  std::string option_before;
  long rank_before = -1, rank_at = -1;
  for (const auto& t : p.in.report["troops"]) {
    if (t["id"] != 1) continue;
    for (const auto& plan : t["plans"]) {
      const long tick = plan["tick"].get<long>();
      if (tick < loss) {
        rank_before = plan["rank"].get<long>();
        option_before = plan["option"].get<std::string>();
      }
      if (tick <= loss) rank_at = plan["rank"].get<long>();
    }
  }
  EXPECT_EQ(option_before, "make_way") << p.in.report["troops"];  // mid-manoeuvre
  EXPECT_GT(rank_before, 1);
  EXPECT_EQ(rank_at, rank_before) << "the successor's rank at the loss";
  for (const auto* r : {&p.dds, &p.in}) expect_survivors_arrive(*r);
  const auto fallback =
      shoal::test::shoal_run({shoal::test::source_path("scenarios/four-way.yaml"), "--lose",
                              "101@310", "--in-process", "--no-coordinator"});
  ASSERT_FALSE(fallback.report.is_null()) << fallback.output;
  EXPECT_EQ(shoal::test::recording_difference(fallback.dir, p.in.dir), "");
}

// Troop 1's leader while troop 1 goes first through the crossing. Its
// successor 102 first planned its way round the wreck from its
// predecessor's last GroupInfo, that is from the wreck itself, drove nose to
// it and stood there: no robot arrived. The way round starts where the new
// leader stands.
TEST(Loss, ASuccessorGoesRoundItsPredecessorsWreckFromWhereItStands) {
  const auto r = shoal::test::shoal_run(
      {shoal::test::source_path("scenarios/four-way.yaml"), "--lose", "101@350", "--in-process"});
  ASSERT_FALSE(r.report.is_null()) << r.output;
  expect_survivors_arrive(r);
}

// Troop 5's leader on the troop's target area, as it parks: the wreck stands
// 9 cm from follower 503's goal, less than a robot's width, and 503 could
// never reach it (at 101@650 before the cluster order raised troops that
// wait where another parks: 16 of 17 arrived, at the time limit). 503 takes
// the lost leader's goal over, and the World judges its arrival there.
TEST(Loss, AMateWhoseGoalAWreckBlocksArrivesAtTheLostRobotsGoal) {
  const auto r = shoal::test::shoal_run(
      {shoal::test::source_path("scenarios/six-ring.yaml"), "--lose", "501@1550", "--in-process"});
  ASSERT_FALSE(r.report.is_null()) << r.output;
  expect_survivors_arrive(r);
  for (const auto& b : r.report["robots"])
    if (b["id"] == 503) {
      EXPECT_DOUBLE_EQ(b["goal"]["x"].get<double>(), 0.8) << b.dump();  // 501's goal
      EXPECT_DOUBLE_EQ(b["goal"]["y"].get<double>(), 1.3856) << b.dump();
    }
}

// Troop 2's leader lost a second in, near its start, which is troop 4's
// target: the wreck stands 12 cm from both of troop 4's follower goals, and
// troop 4 has no lost robot whose goal they could take. They waited beside
// the wreck to the time limit (9 of 11 home). A goal another troop's wreck
// blocks moves off it; the World judges arrival there.
TEST(Loss, AGoalAnotherTroopsWreckBlocksMovesOffItAndIsReached) {
  const auto r = shoal::test::shoal_run(
      {shoal::test::source_path("scenarios/four-way.yaml"), "--lose", "201@20", "--in-process"});
  ASSERT_FALSE(r.report.is_null()) << r.output;
  expect_survivors_arrive(r);
  const double keep =
      2 * shoal::test::kBodyRadius + 2 * shoal::test::kHalfAxle + 0.02;  // wreck_keep of the e-puck
  double wx = 0, wy = 0;
  for (const auto& b : r.report["robots"])
    if (b["id"] == 201) {
      wx = b["final_pose"]["x"].get<double>();
      wy = b["final_pose"]["y"].get<double>();
    }
  int moved = 0;
  for (const auto& b : r.report["robots"])
    if (b["troop"] == 4) {
      const double gx = b["goal"]["x"].get<double>(), gy = b["goal"]["y"].get<double>();
      EXPECT_GE(std::hypot(gx - wx, gy - wy), keep) << b.dump();
      if (b["id"] != 401) moved += std::abs(gy + 1.38) > 1e-6;  // their own: y = -1.38
    }
  EXPECT_EQ(moved, 2);
}

// Troop 4's leader lost at tick 125: its successor's way on passed a follower
// waiting beside the wreck for its slot, which the wreck blocked, to move on;
// the successor waited for that follower to come into its slot. Both waited
// to the time limit, and troop 2, which yields to troop 4, with them (6 of 11
// home). A leader does not wait for a follower whose slot a wreck blocks.
TEST(Loss, ALeaderDoesNotWaitForAFollowerWhoseSlotAWreckBlocks) {
  const auto r = shoal::test::shoal_run(
      {shoal::test::source_path("scenarios/four-way.yaml"), "--lose", "401@125", "--in-process"});
  ASSERT_FALSE(r.report.is_null()) << r.output;
  expect_survivors_arrive(r);
}

// A real kill -9 of troop 3's leader's agent (one process per robot) while
// troop 3, ranked first, crosses. The simulator declares it lost for silence at the tick
// it stopped answering, when RobotState had already said it was live: nobody
// led troop 3 at that tick. Every leader and the coordinator waited for troop
// 3's GroupInfo of that tick, which nobody published, and each was lost in
// turn (all 12 robots lost by tick 303). Now RunStatus says the loss was
// for silence and nobody waits for that sample: the successor leads from the
// next tick, and the outcome is the one of --lose at that tick in-process.
TEST(Loss, KillNineOfALeaderMidManoeuvreLosesOnlyThatRobot) {
  const std::string file = shoal::test::source_path("scenarios/four-way.yaml");
  const auto r = shoal::test::shoal_run({file, "--kill", "301@15", "--loss-timeout", "4"});
  ASSERT_FALSE(r.report.is_null()) << r.output;
  const auto& lost = r.report["summary"]["lost"];
  ASSERT_EQ(lost.size(), 1u) << lost.dump();
  EXPECT_EQ(lost[0]["id"].get<int>(), 301);
  const long tick = lost[0]["tick"].get<long>();
  EXPECT_GE(tick, 300);  // killed at 15 s of the run's clock
  EXPECT_TRUE(r.report["coordinator_lost_tick"].is_null()) << r.report["coordinator_lost_tick"];
  expect_survivors_arrive(r);
  const auto in =
      shoal::test::shoal_run({file, "--lose", "301@" + std::to_string(tick), "--in-process"});
  ASSERT_FALSE(in.report.is_null()) << in.output;
  expect_survivors_arrive(in);
}

// A follower of troop 3 while its troop crosses first: the others all
// arrive, without a collision.
TEST(Loss, LosingAFollowerAtATickIsTheSameOverDdsAsInProcessAndTheOthersArrive) {
  const auto p = run_both("302@300", {"--agent-per-troop"});
  expect_identical_with_loss_at(p, 302, 300);
  for (const auto* r : {&p.dds, &p.in}) {
    const auto& s = r->report["summary"];
    EXPECT_EQ(s["arrived"].get<int>(), 11) << s.dump();
    EXPECT_EQ(s["collisions"].get<int>(), 0) << s.dump();
    EXPECT_EQ(s["end"], "all_settled");
  }
}

// Troop 1 loses its leader (101 at tick 200) and then the successor (102 at
// tick 260): 103 is not one of the two robots whose processes have GroupInfo
// and Arbitration writers before Ready (wiring.h), so it makes them when it
// first leads, and every reader matches them mid-run. Over DDS the run is
// still the in-process run: its first samples wait in the writer's
// TRANSIENT_LOCAL history until the readers match, and lockstep waits for them.
TEST(Loss, AThirdLeaderMakesItsWritersMidRunAndTheRunIsTheSame) {
  const std::string file = shoal::test::source_path("scenarios/four-way.yaml");
  const std::vector<std::string> losses = {"--lose", "101@200", "--lose", "102@260"};
  auto dds_args = losses, in_args = losses;
  dds_args.insert(dds_args.begin(), file);
  in_args.insert(in_args.begin(), file);
  in_args.push_back("--in-process");
  const auto dds = shoal::test::shoal_run(dds_args);
  const auto in = shoal::test::shoal_run(in_args);
  ASSERT_FALSE(dds.report.is_null()) << dds.output;
  ASSERT_FALSE(in.report.is_null()) << in.output;
  EXPECT_EQ(shoal::test::recording_difference(in.dir, dds.dir), "");
  EXPECT_EQ(shoal::test::report_difference(in.report, dds.report), "");
  EXPECT_EQ(dds.report["summary"]["lost"].size(), 2u);
  expect_survivors_arrive(dds);
}
