#include "coordinator_checks.h"

#include <gtest/gtest.h>

namespace shoal::test {

nlohmann::json without_decided_by(nlohmann::json arbitrations) {
  for (auto& a : arbitrations) a.erase("decided_by");
  return arbitrations;
}

bool has_coordinator_process(const nlohmann::json& report) {
  for (const auto& p : report["meta"]["processes"])
    if (p["role"] == "coordinator") return true;
  return false;
}

void expect_all_arrived_safely(const RunResult& r) {
  const auto& sm = r.report["summary"];
  EXPECT_TRUE(sm["all_arrived"].get<bool>()) << sm;
  EXPECT_EQ(sm["collisions"], 0) << sm;
  // Two body radii and 2 cm, centre to centre, between troops.
  EXPECT_GE(sm["min_distance_inter_troop"].get<double>(), 2 * 0.037 + 0.02) << sm;
  // Both promises of the committed claims (docs/method.md "Commitment"):
  // every robot centre inside its troop's claim of the tick before, and no
  // two troops' claims of one tick meeting.
  EXPECT_GT(sm["claims"]["judged"].get<long>(), 100) << sm;
  EXPECT_EQ(sm["claims"]["outside"], 0) << sm;
  EXPECT_EQ(sm["claims"]["conflicts"], 0) << sm;
}

}  // namespace shoal::test
