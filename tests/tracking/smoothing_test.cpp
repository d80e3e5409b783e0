#include "tracking/smoothing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace hoverlab {
namespace {

std::vector<Eigen::Vector3d> Sine(double hz, int n, double fs) {
  std::vector<Eigen::Vector3d> track;
  for (int k = 0; k < n; ++k) track.emplace_back(std::sin(2 * std::numbers::pi * hz * k / fs), 1.0, 0.0);
  return track;
}

double Amplitude(const std::vector<Eigen::Vector3d>& track, int from, int to) {
  double a = 0;
  for (int k = from; k < to; ++k) a = std::max(a, std::abs(track[k].x()));
  return a;
}

TEST(SmoothingTest, HalfPowerAtTheCutoff) {
  // A Gaussian filter passes exp(−(2π f σ)²/2); at the cutoff that is 1/√2 by construction.
  const auto filtered = LowPassGaussian(Sine(25, 2000, 1000), 25, 1000);
  EXPECT_NEAR(Amplitude(filtered, 200, 1800), 1 / std::sqrt(2.0), 0.01);
  EXPECT_NEAR(filtered[1000].y(), 1.0, 1e-12);  // a constant passes unchanged
  EXPECT_NEAR(filtered[0].y(), 1.0, 1e-12);     // also at the truncated ends
  EXPECT_NEAR(Amplitude(LowPassGaussian(Sine(2, 2000, 1000), 25, 1000), 200, 1800), 1.0, 0.005);
}

TEST(SmoothingTest, NoiseFallsAsPredicted) {
  // White noise σ² becomes σ² / (2 σ_t √π) with σ_t in frames (5.3 at 25 Hz, 1000 fps): 0.23 σ.
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0, 1);
  std::vector<Eigen::Vector3d> track(20000);
  for (auto& x : track) x = Eigen::Vector3d(noise(rng), 0, 0);
  const auto filtered = LowPassGaussian(track, 25, 1000);
  double sum = 0;
  for (int k = 100; k < 19900; ++k) sum += filtered[k].x() * filtered[k].x();
  const double sigma_t = std::sqrt(std::log(2.0)) / (2 * std::numbers::pi * 25) * 1000;
  EXPECT_NEAR(std::sqrt(sum / 19800), 1 / std::sqrt(2 * sigma_t * std::sqrt(std::numbers::pi)), 0.01);
}

TEST(SmoothingTest, NanRunsAreFilteredSeparatelyAndOffMeansOff) {
  auto track = Sine(3, 300, 1000);
  track[150] = Eigen::Vector3d::Constant(NAN);
  const auto filtered = LowPassGaussian(track, 25, 1000);
  EXPECT_TRUE(std::isnan(filtered[150].x()));
  EXPECT_TRUE(std::isfinite(filtered[149].x()));
  EXPECT_EQ(LowPassGaussian(track, 0, 1000)[10], track[10]);
}

}  // namespace
}  // namespace hoverlab
