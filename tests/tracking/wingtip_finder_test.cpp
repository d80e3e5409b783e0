#include "tracking/wingtip_finder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace hoverlab {
namespace {

// A wing's outer end: an ellipse with semi-axes 12 px along DIRECTION and 5 px across (radius of
// curvature 2.1 px at the tip, about a wingtip's in the 256-px synthetic footage), grey 0.8 on a
// 0.1 background with read noise σ = 2/255. Each pixel's grey is its coverage, from 16 × 16
// samples (EXACT_COVERAGE), or the sample at its centre only (a renderer without anti-aliasing).
struct Tip {
  cv::Mat grey;
  Eigen::Vector2d tip_uv, body_uv;
};
Tip RenderTip(const Eigen::Vector2d& tip_uv, double direction_rad, bool exact_coverage, unsigned seed) {
  Tip t{cv::Mat(64, 64, CV_32F), tip_uv, Eigen::Vector2d::Zero()};
  const Eigen::Vector2d d(std::cos(direction_rad), std::sin(direction_rad)), across(-d.y(), d.x());
  const double a = 12, b = 5;
  const Eigen::Vector2d centre = tip_uv - a * d;
  t.body_uv = tip_uv - 40 * d;
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 2.0f / 255);
  const int n = exact_coverage ? 16 : 1;
  for (int y = 0; y < t.grey.rows; ++y)
    for (int x = 0; x < t.grey.cols; ++x) {
      int covered = 0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          // Sample positions in DLTdv pixels: pixel (x, y) spans (x + 0.5, x + 1.5).
          const Eigen::Vector2d uv(x + 1 + (n == 1 ? 0.0 : (i + 0.5) / n - 0.5),
                                   y + 1 + (n == 1 ? 0.0 : (j + 0.5) / n - 0.5));
          const Eigen::Vector2d rel = uv - centre;
          covered += std::pow(rel.dot(d) / a, 2) + std::pow(rel.dot(across) / b, 2) <= 1;
        }
      t.grey.at<float>(y, x) = 0.1f + 0.7f * static_cast<float>(covered) / static_cast<float>(n * n) + noise(rng);
    }
  return t;
}

// Errors along the outward direction (bias: positive outside) and their largest norm, over tips
// at sub-pixel offsets and eight directions.
struct Errors {
  double mean_along = 0, max_norm = 0;
};
Errors Measure(bool exact_coverage) {
  Errors e;
  int n = 0;
  for (int k = 0; k < 8; ++k) {
    const double direction = 2 * std::numbers::pi * (k + 0.3) / 8;
    for (double dx : {0.0, 0.25, 0.5, 0.75})
      for (double dy : {0.0, 0.3, 0.6}) {
        const Eigen::Vector2d tip(32 + dx, 32 + dy);
        const Tip t = RenderTip(tip, direction, exact_coverage, static_cast<unsigned>(n + 1));
        const auto found = FindWingtip(WingtipImage{&t.grey, 0.1f, 0.8f}, tip, 12, t.body_uv, 0.2);
        EXPECT_TRUE(found.has_value());
        if (!found) continue;
        const Eigen::Vector2d error = *found - tip;
        e.mean_along += error.dot(Eigen::Vector2d(std::cos(direction), std::sin(direction)));
        e.max_norm = std::max(e.max_norm, error.norm());
        ++n;
      }
  }
  e.mean_along /= n;
  return e;
}

TEST(WingtipFinderTest, SubPixelTipOfAnAntiAliasedOutline) {
  // Exact coverage: the cap-moment estimate is exact for a parabola; the ellipse's departure from
  // one over the 2-px cap, the pixel grid at the cap's cut and the noise leave (measured) a mean
  // of −0.01 px along d and 0.13 px at worst over the 96 tips. 0.05 and 0.2 px leave room for
  // the noise draw; an inward bias like the former band centroid's (0.85 px) fails at once.
  const Errors e = Measure(true);
  EXPECT_LT(std::abs(e.mean_along), 0.05);
  EXPECT_LT(e.max_norm, 0.2);
}

TEST(WingtipFinderTest, NoInwardBiasOnAHardEdgedOutline) {
  // Without anti-aliasing (OSMesa's output) each pixel is all or nothing, so single tips scatter
  // with the pixel grid (measured: 0.57 px at worst) but stay unbiased on average (−0.03 px).
  const Errors e = Measure(false);
  EXPECT_LT(std::abs(e.mean_along), 0.1);
  EXPECT_LT(e.max_norm, 0.75);
}

TEST(WingtipFinderTest, NothingWhereTheWingRunsOutOfTheWindow) {
  const Tip t = RenderTip(Eigen::Vector2d(32, 32), 0.2, true, 1);
  // A window centred 14 px inside the tip along the wing: the lit region reaches its far border.
  const Eigen::Vector2d inside = t.tip_uv - 14 * (t.tip_uv - t.body_uv).normalized();
  EXPECT_FALSE(FindWingtip(WingtipImage{&t.grey, 0.1f, 0.8f}, inside, 6, t.body_uv, 0.2).has_value());
  const cv::Mat dark(64, 64, CV_32F, cv::Scalar(0.1));
  EXPECT_FALSE(FindWingtip(WingtipImage{&dark, 0.1f, 0.8f}, t.tip_uv, 12, t.body_uv, 0.2).has_value());
}

}  // namespace
}  // namespace hoverlab
