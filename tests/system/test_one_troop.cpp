// One troop of 7, one process per robot, over DDS. The plain run (lockstep,
// default options) is shared with the determinism and discovery tests.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "epuck.h"
#include "run_support.h"
#include "svg_count.h"

using shoal::test::count_class;
using shoal::test::shared_run;
using shoal::test::shoal_run;

TEST(OneTroop, SevenProcessesArriveInFormationWithoutCollision) {
  const auto r = shared_run({shoal::test::source_path("scenarios/one-troop.yaml")});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto& rep = r.report;
  ASSERT_FALSE(rep.is_null()) << r.output;
  const auto& s = rep["summary"];
  EXPECT_TRUE(s["all_arrived"].get<bool>());
  EXPECT_EQ(s["collisions"].get<int>(), 0);
  EXPECT_TRUE(s["min_distance_inter_troop"].is_null());
  EXPECT_GT(s["min_distance_intra_troop"].get<double>(), 2 * shoal::test::kBodyRadius);
  ASSERT_FALSE(s["formation_rms"].is_null());
  EXPECT_LT(s["formation_rms"].get<double>(), 0.02);
  EXPECT_GT(s["makespan"].get<double>(), 2.0 / 0.08);  // it cannot beat cruise speed

  // The cruise window spans most of the route, so the rms is not taken over a few ticks.
  const auto& win = rep["troops"][0]["cruise_window"];
  ASSERT_FALSE(win.is_null());
  EXPECT_GT(win["to"].get<int>() - win["from"].get<int>(), 300);

  ASSERT_EQ(rep["robots"].size(), 7u);
  for (const auto& b : rep["robots"]) {
    EXPECT_TRUE(b["arrived"].get<bool>()) << b.dump();
    EXPECT_FALSE(b["lost"].get<bool>());
    EXPECT_LT(b["goal_distance"].get<double>(), 0.03);
    EXPECT_NEAR(b["path_length"].get<double>(), 2.0, 0.05);
    EXPECT_GT(b["energy"].get<double>(), 0.0);
  }

  // Seven distinct agent processes and participants, plus the simulator's.
  std::set<long> pids;
  std::set<std::string> guids;
  for (const auto& [id, p] : rep["meta"]["robots"].items()) {
    pids.insert(p["pid"].get<long>());
    guids.insert(p["participant"].get<std::string>());
  }
  EXPECT_EQ(pids.size(), 7u);
  EXPECT_EQ(guids.size(), 7u);
  EXPECT_EQ(pids.count(rep["meta"]["simulator"]["pid"].get<long>()), 0u);

  // The run folder: recording, picture, and every process's log.
  namespace fs = std::filesystem;
  for (const char* f : {"recording.csv", "trajectories.svg", "sim.log", "scenario.yaml"})
    EXPECT_TRUE(fs::exists(r.dir + "/" + f)) << f;
  for (int id = 1; id <= 7; ++id)
    EXPECT_TRUE(fs::exists(r.dir + "/agent-" + std::to_string(id) + ".log")) << id;
  const std::string svg = shoal::test::read_file(r.dir + "/trajectories.svg");
  EXPECT_EQ(count_class(svg, "path"), 7);
  EXPECT_EQ(count_class(svg, "start"), 7);
  EXPECT_EQ(count_class(svg, "goal"), 7);
  // recording: schema and column lines + 7 lines per tick, ticks 0..N
  const std::string rec = shoal::test::read_file(r.dir + "/recording.csv");
  EXPECT_EQ(static_cast<long>(std::count(rec.begin(), rec.end(), '\n')),
            2 + 7 * (s["ticks"].get<long>() + 1));
  EXPECT_EQ(rec.rfind("# shoal.recording/2\n", 0), 0u);
  EXPECT_EQ(r.report["schema"], "shoal.report/3");
  // claims.csv: one line per entry holding a tick, for every troop and tick judged.
  const std::string claims = shoal::test::read_file(r.dir + "/claims.csv");
  // (The claims of the run's last 20 ticks are not judged: docs/report.md.)
  EXPECT_EQ(static_cast<long>(std::count(claims.begin(), claims.end(), '\n')),
            1 + r.report["claims"]["lines"].get<long>());
  EXPECT_GE(r.report["claims"]["lines"].get<long>(), s["ticks"].get<long>() - 20);
}

TEST(OneTroop, OneProcessHostingTheWholeTroopGivesTheSameRun) {
  const auto per_robot = shared_run({shoal::test::source_path("scenarios/one-troop.yaml")});
  const auto per_troop =
      shoal_run({shoal::test::source_path("scenarios/one-troop.yaml"), "--agent-per-troop"});
  ASSERT_EQ(per_troop.exit_code, 0) << per_troop.output;
  ASSERT_EQ(per_robot.exit_code, 0) << per_robot.output;
  std::set<long> pids;
  for (const auto& [id, p] : per_troop.report["meta"]["robots"].items())
    pids.insert(p["pid"].get<long>());
  EXPECT_EQ(pids.size(), 1u);
  EXPECT_EQ(per_troop.report["recording_digest"], per_robot.report["recording_digest"]);
}
