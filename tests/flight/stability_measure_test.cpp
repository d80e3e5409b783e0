#include "sim/flight/stability_measure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hoverlab {
namespace {

TEST(StabilityMeasureTest, CycleMeansAreExactForLinearSignalsAndFullPeriods) {
  const int n = 16;
  CycleMeans linear(n), sine(n);
  for (int k = 0; k <= 3 * n; ++k) {
    const double t = double(k) / n;  // in cycles
    linear.Add(2 + 5 * t);
    sine.Add(1 + std::sin(2 * std::numbers::pi * t));
  }
  ASSERT_EQ(linear.means().size(), 3u);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(linear.means()[c], 2 + 5 * (c + 0.5), 1e-14);  // the trapezoidal rule is exact for lines
    EXPECT_NEAR(sine.means()[c], 1.0, 1e-15);                  // and for a full period of a trigonometric polynomial
  }
  EXPECT_NEAR(PeakDeviationFromFirst(linear.means()), 10.0, 1e-13);
}

TEST(StabilityMeasureTest, NoCompletedCycleHasNoMeasure) {
  CycleMeans means(10);
  for (int k = 0; k < 10; ++k) means.Add(k);
  EXPECT_TRUE(means.means().empty());
  EXPECT_TRUE(std::isnan(PeakDeviationFromFirst(means.means())));
  EXPECT_EQ(PeakDeviationFromFirst({3.0, 1.0, 4.5}), 2.0);
}

}  // namespace
}  // namespace hoverlab
