// The paper's three experiments, 3+4 and 6+6, over DDS processes in
// lockstep with the Lorenz method, and the in-process runner's equality.
#include <gtest/gtest.h>

#include "run_support.h"
#include "svg_count.h"

using shoal::test::count_class;
using shoal::test::shoal_run;
using shoal::test::source_path;

namespace {

struct Paper {
  const char* scenario;
  const char* kind;  // head-on, same-direction, oblique
};

void PrintTo(const Paper& p, std::ostream* os) {
  *os << p.scenario;
}

class PaperScenario : public ::testing::TestWithParam<Paper> {};

const nlohmann::json& troop_of(const nlohmann::json& report, long id) {
  for (const auto& t : report["troops"])
    if (t["id"].get<long>() == id) return t;
  throw std::runtime_error("no troop " + std::to_string(id));
}

TEST_P(PaperScenario, EveryRobotArrivesAndThePriorityTroopIsUndisturbed) {
  const Paper& p = GetParam();
  const std::string file = source_path(std::string("scenarios/") + p.scenario + ".yaml");
  const auto r = shoal_run({file});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto& rep = r.report;
  const auto& s = rep["summary"];
  EXPECT_EQ(rep["strategy"], "lorenz");
  EXPECT_TRUE(s["all_arrived"].get<bool>());
  EXPECT_EQ(s["collisions"].get<int>(), 0);
  EXPECT_GE(s["min_distance_inter_troop"].get<double>(), 2 * 0.037 + 0.02);
  ASSERT_FALSE(s["priority_troop"].is_null());
  EXPECT_LE(s["priority_deviation"].get<double>(), 0.01);
  EXPECT_LE(std::abs(s["priority_delay"].get<long>()), 1);

  // The priority troop never leaves maintenance; the other one avoids.
  const long pt = s["priority_troop"].get<long>();
  const long nt = pt == 1 ? 2 : 1;
  for (const auto& ph : troop_of(rep, pt)["phases"])
    EXPECT_TRUE(ph["phase"] == "maintenance" || ph["phase"] == "arrived") << ph.dump();
  const auto& n = troop_of(rep, nt);
  ASSERT_EQ(n["bypasses"].size(), 1u) << n.dump();
  const auto& bypass = n["bypasses"][0];
  if (std::string(p.kind) == "head-on") {
    EXPECT_EQ(bypass["kind"], "split");
    EXPECT_EQ(bypass["subgroups"].get<int>(), 2);
  } else if (std::string(p.kind) == "oblique") {
    // Section 6 decides: a split, or one lobe; the report says which.
    EXPECT_TRUE(bypass["kind"] == "split" || bypass["kind"] == "one_lobe") << bypass.dump();
    EXPECT_EQ(bypass["subgroups"].get<int>(), bypass["kind"] == "split" ? 2 : 1);
  }
  // One troop again before its target: it reunites, then arrives.
  std::vector<std::string> phases;
  for (const auto& ph : n["phases"]) phases.push_back(ph["phase"].get<std::string>());
  ASSERT_GE(phases.size(), 4u) << n.dump();
  EXPECT_EQ(phases.front(), "maintenance");
  EXPECT_EQ(phases[1], "bifurcation");
  EXPECT_EQ(phases[phases.size() - 2], "reaching");
  EXPECT_EQ(phases.back(), "arrived");

  // The in-process runner steps the same objects: the same report, bit for bit.
  const auto in = shoal_run({file, "--in-process"});
  ASSERT_EQ(in.exit_code, 0) << in.output;
  EXPECT_EQ(in.report["meta"]["runner"], "in-process");
  EXPECT_EQ(rep["meta"]["runner"], "dds");
  EXPECT_EQ(shoal::test::report_difference(in.report, rep), "");
  EXPECT_EQ(shoal::test::recording_difference(in.dir, r.dir), "");
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperScenario,
                         ::testing::Values(Paper{"paper-head-on", "head-on"},
                                           Paper{"paper-same-direction", "same-direction"},
                                           Paper{"paper-oblique", "oblique"},
                                           Paper{"paper-head-on-6x6", "head-on"},
                                           Paper{"paper-same-direction-6x6", "same-direction"},
                                           Paper{"paper-oblique-6x6", "oblique"}),
                         [](const auto& param_info) {
                           std::string n = param_info.param.scenario;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(PaperPicture, HeadOnMarksTheSplitBothApogeesAndTheReunion) {
  const auto r = shoal_run({source_path("scenarios/paper-head-on.yaml"), "--in-process"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string svg = shoal::test::read_file(r.dir + "/trajectories.svg");
  EXPECT_EQ(count_class(svg, "split"), 1);
  EXPECT_EQ(count_class(svg, "apogee"), 2);
  EXPECT_EQ(count_class(svg, "reunion"), 1);
  // A dot every 100 ticks (5 s at dt 0.05) on each robot's path, ticks 0..N, and one scale bar.
  EXPECT_EQ(count_class(svg, "time-tick"), 7 * (r.report["summary"]["ticks"].get<long>() / 100));
  EXPECT_EQ(count_class(svg, "scale-bar"), 1);
}

TEST(Strategies, NoneAndKeepRightAreRecordedAndRun) {
  for (const char* st : {"none", "keep-right"}) {
    const auto r =
        shoal_run({source_path("scenarios/paper-head-on.yaml"), "--in-process", "--strategy", st});
    ASSERT_FALSE(r.report.is_null()) << r.output;
    EXPECT_EQ(r.report["strategy"], st);
    // Neither baseline splits the troop.
    for (const auto& t : r.report["troops"]) EXPECT_TRUE(t["bypasses"].empty()) << st;
  }
}

}  // namespace
