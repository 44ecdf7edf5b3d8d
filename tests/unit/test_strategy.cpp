// Unit tests of core/method/strategy: the rules each Strategy of the scenario
// stands for, on plain LocalInfo and GroupInfo values (no TroopBrain).
#include <gtest/gtest.h>

#include "epuck.h"
#include "method/strategy.h"

namespace shoal {
namespace {

using test::kBodyRadius;

GroupInfo troop(TroopId id, double hull_radius) {
  GroupInfo g;
  g.troop = id;
  g.hull_radius = hull_radius;
  return g;
}

TEST(StrategyRules, LorenzRunsTheWholeMethod) {
  const auto rules = make_strategy_rules(Strategy::lorenz);
  EXPECT_TRUE(rules->arbitrates_clusters());
  EXPECT_TRUE(rules->parks_among_parked());
  EXPECT_TRUE(rules->clears_on_parking());
  EXPECT_EQ(rules->latched_answer(Resolution::yield), Maneuver::yield);
  EXPECT_EQ(rules->latched_answer(Resolution::follow), Maneuver::follow);
  EXPECT_EQ(rules->latched_answer(Resolution::bypass), Maneuver::none);
  LocalInfo p;
  EXPECT_FALSE(rules->answers_alone(p, troop(1, 0.1), troop(2, 0.2), kBodyRadius));
  EXPECT_EQ(p.maneuver, Maneuver::none);
  EXPECT_EQ(p.route_shift, 0);
}

TEST(StrategyRules, NoneKeepsFormationAndLocalAvoidanceOnly) {
  const auto rules = make_strategy_rules(Strategy::none);
  EXPECT_FALSE(rules->arbitrates_clusters());
  EXPECT_FALSE(rules->parks_among_parked());
  EXPECT_FALSE(rules->clears_on_parking());
  for (Resolution r : {Resolution::yield, Resolution::follow, Resolution::bypass})
    EXPECT_EQ(rules->latched_answer(r), Maneuver::none);
  LocalInfo p;
  EXPECT_TRUE(rules->answers_alone(p, troop(1, 0.1), troop(2, 0.2), kBodyRadius));
  EXPECT_EQ(p.maneuver, Maneuver::none);
  EXPECT_EQ(p.route_shift, 0);
}

TEST(StrategyRules, KeepRightShiftsToTheRightByHalfTheRoomBothNeed) {
  const auto rules = make_strategy_rules(Strategy::keep_right);
  EXPECT_FALSE(rules->arbitrates_clusters());
  EXPECT_FALSE(rules->parks_among_parked());
  EXPECT_FALSE(rules->clears_on_parking());
  EXPECT_EQ(rules->latched_answer(Resolution::yield), Maneuver::none);
  LocalInfo p;
  const double r = kBodyRadius;
  EXPECT_TRUE(rules->answers_alone(p, troop(1, 0.1), troop(2, 0.2), r));
  EXPECT_EQ(p.maneuver, Maneuver::keep_right);
  EXPECT_DOUBLE_EQ(p.route_shift, -(0.1 + 0.2 + 2 * r + (2 * r + 0.05)) / 2);
}

}  // namespace
}  // namespace shoal
