#include "tracking/half_strokes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace hoverlab {
namespace {

// A tip sweeping ±30 mm along X about a still body at F Hz with phase 0.37 rad.
std::vector<Eigen::Vector3d> Sweep(int n, double fs, double hz, double noise_m, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, noise_m);
  std::vector<Eigen::Vector3d> tip;
  for (int k = 0; k < n; ++k) {
    const double wt = 2 * std::numbers::pi * hz * k / fs + 0.37;
    tip.emplace_back(0.03 * std::cos(wt) + noise(rng), 0.04 + noise(rng), 0.01 * std::cos(wt) + noise(rng));
  }
  return tip;
}

TEST(HalfStrokesTest, ReversalsAtTheExtremaToSubframeTime) {
  const int n = 500;
  const auto tip = Sweep(n, 1000, 25, 0, 0);
  const std::vector<Eigen::Vector3d> centre(n, Eigen::Vector3d::Zero());
  const WingStrokes strokes = DetectHalfStrokes(Wing::kLeft, tip, std::vector<bool>(n, false), centre,
                                                Eigen::Vector3d::UnitX(), 1000);
  EXPECT_NEAR(strokes.wingbeat_hz, 25, 1e-3);
  ASSERT_GE(strokes.reversals.size(), 20u);
  for (const Reversal& r : strokes.reversals) {
    // Extrema of cos(ωt + 0.37) at ωt + 0.37 = kπ.
    const double k = std::round((2 * std::numbers::pi * 25 * r.time_s + 0.37) / std::numbers::pi);
    const double truth = (k * std::numbers::pi - 0.37) / (2 * std::numbers::pi * 25);
    EXPECT_NEAR(r.time_s, truth, 0.05e-3);
    EXPECT_EQ(r.anterior, static_cast<long>(k) % 2 == 0);
  }
  EXPECT_EQ(strokes.half_strokes.size(), strokes.reversals.size() - 1);
  EXPECT_GT(strokes.stroke_direction_in_calib.x(), 0.9);
}

TEST(HalfStrokesTest, NoiseDoesNotSplitAReversal) {
  const int n = 500;
  const auto tip = Sweep(n, 1000, 25, 0.5e-3, 3);
  const std::vector<Eigen::Vector3d> centre(n, Eigen::Vector3d::Zero());
  const WingStrokes strokes = DetectHalfStrokes(Wing::kRight, tip, std::vector<bool>(n, false), centre,
                                                Eigen::Vector3d::UnitX(), 1000);
  // 500 frames hold 12.5 wingbeats: 25 reversals, less the first lobe, which starts mid-stroke.
  EXPECT_EQ(strokes.reversals.size(), 24u);
  for (std::size_t i = 1; i < strokes.reversals.size(); ++i) {
    EXPECT_NE(strokes.reversals[i].anterior, strokes.reversals[i - 1].anterior);
  }
}

TEST(HalfStrokesTest, TooShortForAWingbeat) {
  const int n = 30;
  const auto tip = Sweep(n, 1000, 25, 0, 0);
  const WingStrokes strokes = DetectHalfStrokes(Wing::kLeft, tip, std::vector<bool>(n, false),
                                                std::vector<Eigen::Vector3d>(n, Eigen::Vector3d::Zero()),
                                                Eigen::Vector3d::UnitX(), 1000);
  EXPECT_TRUE(std::isnan(strokes.wingbeat_hz));
  EXPECT_TRUE(strokes.half_strokes.empty());
}

}  // namespace
}  // namespace hoverlab
