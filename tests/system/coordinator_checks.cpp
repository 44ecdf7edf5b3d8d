#include "coordinator_checks.h"

#include <gtest/gtest.h>

#include "priority_beliefs.h"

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
  unsigned long ticks = 0;
  const auto two = two_priorities_in_a_cluster(r.dir, &ticks);
  EXPECT_GT(ticks, 100u);
  for (const auto& t : two)
    ADD_FAILURE() << "tick " << t.tick << ": troops " << t.first << " and " << t.second
                  << " both move as priority in one cluster";
}

}  // namespace shoal::test
