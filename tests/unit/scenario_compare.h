#pragma once
// Helper of the scenario unit tests: two scenarios hold the same troops,
// compared exactly (a generated troop must be the hand-written one, not near it).
#include <gtest/gtest.h>

#include "scenario/scenario.h"

namespace shoal::test {

inline void expect_same_troops(const Scenario& a, const Scenario& b) {
  ASSERT_EQ(a.troops.size(), b.troops.size());
  for (std::size_t k = 0; k < a.troops.size(); ++k) {
    const TroopSpec &x = a.troops[k], &y = b.troops[k];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.robots, y.robots);
    EXPECT_EQ(x.start, y.start) << "troop " << x.id;  // exact, not near
    EXPECT_EQ(x.target, y.target) << "troop " << x.id;
    EXPECT_EQ(x.cruise_speed, y.cruise_speed) << "troop " << x.id;
    EXPECT_EQ(x.formation.shape, y.formation.shape);
    ASSERT_EQ(x.formation.slots.size(), y.formation.slots.size());
    for (std::size_t i = 0; i < x.formation.slots.size(); ++i) {
      EXPECT_EQ(x.formation.slots[i].l, y.formation.slots[i].l);
      EXPECT_EQ(x.formation.slots[i].psi, y.formation.slots[i].psi);
    }
  }
}

}  // namespace shoal::test
