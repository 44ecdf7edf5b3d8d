#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "text/number_text.h"

using namespace shoal::text;

TEST(NumberText, FixedKeepsTheDecimalsAsked) {
  EXPECT_EQ(fixed(0.5, 2), "0.50");
  EXPECT_EQ(fixed(2.0, 1), "2.0");
  EXPECT_EQ(fixed(12.345, 0), "12");
  EXPECT_EQ(fixed(-0.125, 2), "-0.12");  // printf rounds the binary value, half to even here
  EXPECT_EQ(fixed(100.0 * 2 / 3, 1), "66.7");
}

TEST(NumberText, FixedOfAHugeNumberIsWhole) {
  const std::string s = fixed(1e80, 2);
  EXPECT_EQ(s.size(), 84u);  // 81 digits, the point and two decimals
  EXPECT_EQ(s.substr(s.size() - 3), ".00");
}

TEST(NumberText, GeneralIsPrintfsG) {
  EXPECT_EQ(general(0.5), "0.5");
  EXPECT_EQ(general(3.0), "3");
  EXPECT_EQ(general(1e-7), "1e-07");
  EXPECT_EQ(general(1234567.0), "1.23457e+06");
  EXPECT_EQ(general(0.1 + 0.2), "0.3");
  EXPECT_EQ(general(2.5, 1), "2");
  EXPECT_EQ(general(INFINITY), "inf");
}

TEST(NumberText, RoundTripReadsBackExactly) {
  for (double x : {0.1, 0.1 + 0.2, 1.0 / 3.0, -2.5e-300, 6.02214076e23, 0.0}) {
    const std::string s = round_trip(x);
    EXPECT_EQ(std::stod(s), x) << s;
  }
  EXPECT_EQ(round_trip(0.1), "0.10000000000000001");
  EXPECT_EQ(round_trip(60.0), "60");
}
