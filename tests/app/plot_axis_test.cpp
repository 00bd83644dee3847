// Plot axes (app/studio/core/plot_axis.h): nice ticks cover the data, labels carry the
// decimals the step needs, legend names drop the author's prefix and suffix.
#include <gtest/gtest.h>

#include <cmath>

#include "app/studio/core/plot_axis.h"

using namespace grove::studio;

TEST(PlotAxis, NiceTicksCoverTheRangeWithRoundSteps) {
  AxisTicks t = nice_ticks(0.03, 0.97, 4);
  EXPECT_DOUBLE_EQ(t.step, 0.5);
  EXPECT_LE(t.lo, 0.03);
  EXPECT_GE(t.hi, 0.97);
  EXPECT_LE(t.values.size(), 6u);
  EXPECT_GE(t.values.size(), 3u);
  for (double v : t.values) {
    const double k = v / t.step;
    EXPECT_NEAR(k, std::round(k), 1e-9) << v;
  }
  AxisTicks big = nice_ticks(-1234, 5678, 5);
  EXPECT_DOUBLE_EQ(big.step, 2000);
  EXPECT_LE(big.lo, -1234);
  EXPECT_GE(big.hi, 5678);
}

TEST(PlotAxis, FlatAndBadRangesStillGiveAnAxis) {
  AxisTicks flat = nice_ticks(1.0, 1.0);
  EXPECT_LT(flat.lo, 1.0);
  EXPECT_GT(flat.hi, 1.0);
  AxisTicks nan = nice_ticks(std::nan(""), 3.0);
  EXPECT_FALSE(nan.values.empty());
  for (double v : nice_ticks(-0.5, 0.5).values) EXPECT_NE(tick_label(v, 0.25), "-0.00");
}

TEST(PlotAxis, LabelsAndLegendNames) {
  EXPECT_EQ(tick_label(0.25, 0.25), "0.25");
  EXPECT_EQ(tick_label(-2, 1), "-2");
  EXPECT_EQ(tick_label(1.5, 0.5), "1.5");
  EXPECT_EQ(tick_label(250000, 50000), "2.5e+05");
  EXPECT_EQ(short_component_name("language/left_hand_height_reward"), "left_hand_height");
  EXPECT_EQ(short_component_name("posture"), "posture");
  EXPECT_EQ(short_component_name("language/"), "language/");
}
