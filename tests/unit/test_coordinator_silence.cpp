// Unit tests of simulator/coordinator_silence: when the simulator declares the
// coordinator lost, so that the leaders waiting on it decide on their own.
#include <gtest/gtest.h>

#include "coordinator_silence.h"

namespace shoal {
namespace {

using Time = CoordinatorSilence::Time;
using std::chrono::milliseconds;

const Time t0{};

CoordinatorSilence at_tick(Tick k) {
  CoordinatorSilence c;
  c.tick = k;
  c.answered_at = c.heard_at = t0;
  c.limit_s = 5;
  return c;
}

TEST(CoordinatorSilence, NothingIsLostBeforeTheFirstTick) {
  EXPECT_FALSE(coordinator_silent(at_tick(0), t0 + milliseconds(60000)));
}

TEST(CoordinatorSilence, AnUnansweredStampCountsFromWhenItBecameAnswerable) {
  CoordinatorSilence c = at_tick(10);
  c.answered = 7;                             // 8 and 9 unanswered
  c.answerable_at = t0 + milliseconds(3000);  // tick 9 went out then
  EXPECT_FALSE(coordinator_silent(c, t0 + milliseconds(7999)));
  EXPECT_TRUE(coordinator_silent(c, t0 + milliseconds(8000)));
  // Its repeats say it lives, not that it answered: they do not hold it.
  c.heard_at = t0 + milliseconds(7900);
  EXPECT_TRUE(coordinator_silent(c, t0 + milliseconds(8000)));
}

TEST(CoordinatorSilence, AnsweredUpToDateItIsLostOnlyWhenHeardNoMore) {
  CoordinatorSilence c = at_tick(10);
  c.answered = 9;
  c.answered_at = t0;
  // Still sending its last answer while the swarm is slow: alive.
  c.heard_at = t0 + milliseconds(59800);
  EXPECT_FALSE(coordinator_silent(c, t0 + milliseconds(60000)));
  // Killed just after its answer: nothing more from it.
  c.heard_at = t0;
  EXPECT_FALSE(coordinator_silent(c, t0 + milliseconds(4999)));
  EXPECT_TRUE(coordinator_silent(c, t0 + milliseconds(5000)));
}

}  // namespace
}  // namespace shoal
