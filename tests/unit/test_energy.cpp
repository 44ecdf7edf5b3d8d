// Unit tests of core/control/energy: the power formula and a stopped robot's
// idle draw (docs/method.md "The laws").
#include <gtest/gtest.h>

#include "control/energy.h"
#include "epuck.h"

namespace shoal {
namespace {

using test::kHalfAxle;

// -------------------------------------------------------------- energy

TEST(Energy, PowerFormula) {
  const EnergyParams p;
  const double b = kHalfAxle;
  EXPECT_DOUBLE_EQ(power({0, 0}, b, p), p.p_idle);
  // Straight at 0.1 m/s: both wheels 0.1 -> 0.1 + 5 * 0.2 = 1.1 W.
  EXPECT_NEAR(power({0.1, 0}, b, p), 1.1, 1e-12);
  // Tightest forward turn: inner wheel 0, outer 2 v.
  EXPECT_NEAR(power({0.05, 0.05 / b}, b, p), 0.1 + 5 * 0.1, 1e-12);
  // Opposite wheels count by magnitude: 0.1 + 5 * (0.053 + 0.053).
  EXPECT_NEAR(power({0.0, 2.0}, b, p), 0.1 + 5 * 0.106, 1e-12);
  EnergyParams q;
  q.p_idle = 0.3;
  q.k_m = 2.0;
  EXPECT_NEAR(power({0.1, 1.0}, b, q), 0.3 + 2 * (0.0735 + 0.1265), 1e-12);
}

TEST(Energy, StoppedRobotDrawsIdleOverARun) {
  const EnergyParams p;
  double e = 0;
  for (int k = 0; k < 200; ++k) e += power({0, 0}, kHalfAxle, p) * 0.05;
  EXPECT_NEAR(e, p.p_idle * 10.0, 1e-12);
}

}  // namespace
}  // namespace shoal
