// Nice ticks (1-2-5 steps covering the data or inside fixed ends) and the number formats.
#include "plot/nice_ticks.h"

#include <gtest/gtest.h>

namespace unfurl {
namespace {

std::vector<double> Range(double from, double to, double step) {
  std::vector<double> v;
  for (int i = 0; from + i * step <= to + 1e-9 * step; ++i) v.push_back(from + i * step);
  return v;
}

void ExpectValues(const AxisTicks& ticks, const std::vector<double>& want) {
  ASSERT_EQ(ticks.values.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(ticks.values[i], want[i], 1e-12) << i;
}

TEST(NiceTicksTest, ZeroToSeventyTwoGoesByTensToEighty) {
  const AxisTicks ticks = NiceTicks(0, 72.3, 8);
  EXPECT_EQ(ticks.lo, 0);
  EXPECT_EQ(ticks.hi, 80);
  EXPECT_EQ(ticks.step, 10);
  EXPECT_EQ(ticks.decimals, 0);
  ExpectValues(ticks, Range(0, 80, 10));
}

TEST(NiceTicksTest, RockerAngleGoesFromHundredToHundredEighty) {
  // the rib's angle over the thesis's drive, 103.32 -> 179.43 deg
  const AxisTicks ticks = NiceTicks(103.3, 179.4, 8);
  EXPECT_EQ(ticks.lo, 100);
  EXPECT_EQ(ticks.hi, 180);
  EXPECT_TRUE(ticks.step == 10 || ticks.step == 20) << ticks.step;
  ExpectValues(ticks, Range(100, 180, ticks.step));
}

TEST(NiceTicksTest, FewerTicksWidenTheStep) {
  const AxisTicks ticks = NiceTicks(0, 72.3, 5);
  EXPECT_EQ(ticks.step, 20);
  ExpectValues(ticks, Range(0, 80, 20));
}

TEST(NiceTicksTest, DecimalStepsAreExactMultiples) {
  const AxisTicks ticks = NiceTicks(0, 1, 6);
  EXPECT_EQ(ticks.step, 0.2);
  EXPECT_EQ(ticks.decimals, 1);
  ASSERT_EQ(ticks.values.size(), 6u);
  // 3 * 0.1 would be 0.30000000000000004; the ticks are i * 2 / 10
  EXPECT_EQ(ticks.values[3], 0.6);
  const AxisTicks small = NiceTicks(0.001, 0.0072, 8);
  EXPECT_EQ(small.step, 0.001);
  EXPECT_EQ(small.decimals, 3);
  EXPECT_EQ(small.values[2], 0.003);
}

TEST(NiceTicksTest, NegativeRangesAndLargeOnes) {
  // the feasible theta1 interval, deg: 12 ticks by 20 are further from 8 than 6 by 50
  ExpectValues(NiceTicks(-126.05, 76.05, 8), Range(-150, 100, 50));
  const AxisTicks big = NiceTicks(1810.4, 2635.6, 8);
  EXPECT_EQ(big.lo, 1800);
  EXPECT_EQ(big.hi, 2700);
  EXPECT_EQ(big.step, 100);
}

TEST(NiceTicksTest, FixedEndsStayAndTicksFallInside) {
  const AxisTicks ticks = NiceTicks(0, 72.3, 8, true, true);
  EXPECT_EQ(ticks.lo, 0);
  EXPECT_EQ(ticks.hi, 72.3);
  ExpectValues(ticks, Range(0, 70, 10));
  const AxisTicks one = NiceTicks(3, 97, 8, true, false);
  EXPECT_EQ(one.lo, 3);
  EXPECT_EQ(one.hi, 100);
  EXPECT_EQ(one.values.front(), 10);
  EXPECT_EQ(one.values.back(), 100);
}

TEST(NiceTicksTest, ZeroWidthRangesAreWidened) {
  const AxisTicks at_five = NiceTicks(5, 5, 8);
  EXPECT_LT(at_five.lo, 5);
  EXPECT_GT(at_five.hi, 5);
  const AxisTicks at_zero = NiceTicks(0, 0, 8);
  EXPECT_LE(at_zero.lo, -1);
  EXPECT_GE(at_zero.hi, 1);
  const AxisTicks fixed_lo = NiceTicks(0, 0, 8, true, false);
  EXPECT_EQ(fixed_lo.lo, 0);
  EXPECT_GE(fixed_lo.hi, 1);
}

TEST(FormatTest, TickLabels) {
  EXPECT_EQ(FormatTickLabel(80, 0), "80");
  EXPECT_EQ(FormatTickLabel(0.6, 1), "0.6");
  EXPECT_EQ(FormatTickLabel(0.1 + 0.2, 1), "0.3");
  EXPECT_EQ(FormatTickLabel(-20, 0), "\u221220");
  EXPECT_EQ(FormatTickLabel(-1e-17, 2), "0.00");
}

TEST(FormatTest, ShortestRoundTrips) {
  EXPECT_EQ(FormatShortest(0.3), "0.3");
  EXPECT_EQ(FormatShortest(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(FormatShortest(70), "70");
  EXPECT_EQ(FormatShortest(-2.5), "-2.5");
  EXPECT_EQ(FormatShortest(1e-20), "1e-20");
  EXPECT_EQ(FormatShortest(-2.5e300), "-2.5e+300");
  EXPECT_EQ(FormatShortest(0), "0");
  EXPECT_EQ(FormatShortest(1000), "1000");
  EXPECT_EQ(FormatShortest(0.001), "0.001");
  EXPECT_EQ(FormatShortest(103.32464), "103.32464");
}

}  // namespace
}  // namespace unfurl
