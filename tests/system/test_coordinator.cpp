// Issue 4 (in part): shoal-coordinator as a real process. It takes part in
// the start handshake, arbitrates the risk clusters of four-way from the
// leaders' GroupInfo over DDS, and its arbitrations are the very ones the
// leaders reach by themselves (the fallback, recorded in-process).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "run_support.h"

using shoal::test::shoal_run;
using shoal::test::source_path;

namespace {

nlohmann::json without_decided_by(nlohmann::json arbitrations) {
  for (auto& a : arbitrations) a.erase("decided_by");
  return arbitrations;
}

bool has_coordinator_process(const nlohmann::json& report) {
  for (const auto& p : report["meta"]["processes"])
    if (p["role"] == "coordinator") return true;
  return false;
}

TEST(Coordinator, ArbitratesFourWayAsTheLeadersDo) {
  const std::string file = source_path("scenarios/four-way.yaml");
  // One agent per troop keeps the run short; the coordinator is its own process.
  const auto dds = shoal_run({file, "--agent-per-troop", "--quiet"});
  ASSERT_FALSE(dds.report.is_null()) << dds.output;
  EXPECT_TRUE(has_coordinator_process(dds.report));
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
    EXPECT_GE(members.size(), 3u) << a;
    EXPECT_EQ(a["epoch"].get<long>(), a["tick"].get<long>() + 1);
    EXPECT_GE(a["stamp"].get<long>(), a["tick"].get<long>());
  }
  // The first: the four troops meeting at the crossroads, troop 1 (the
  // fastest: largest f) first, troop 2 next; it binds all four.
  EXPECT_EQ(arbs[0]["priority"], 1);
  EXPECT_EQ(arbs[0]["active"], 2);

  // The leaders run the same rule on the same samples: the same arbitrations.
  const auto in = shoal_run({file, "--in-process", "--quiet"});
  ASSERT_FALSE(in.report.is_null()) << in.output;
  for (const auto& a : in.report["arbitrations"]) EXPECT_EQ(a["decided_by"], "fallback");
  EXPECT_EQ(without_decided_by(in.report["arbitrations"]), without_decided_by(arbs));
  // The robots move the same way whether a coordinator runs or not.
  EXPECT_EQ(shoal::test::read_file(in.dir + "/recording.csv"),
            shoal::test::read_file(dds.dir + "/recording.csv"));
}

TEST(Coordinator, NoCoordinatorFlagStartsNone) {
  const auto r = shoal_run({source_path("scenarios/four-way.yaml"), "--agent-per-troop",
                            "--no-coordinator", "--quiet"});
  ASSERT_FALSE(r.report.is_null()) << r.output;
  EXPECT_FALSE(has_coordinator_process(r.report));
  EXPECT_TRUE(r.report["arbitrations"].empty());
}

}  // namespace
