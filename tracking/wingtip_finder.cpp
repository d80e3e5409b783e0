#include "tracking/wingtip_finder.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hoverlab {
namespace {

constexpr double kCapDepthPx = 2.0;      // s₀ = s_farthest − this
constexpr double kLevelDepthPx = 5.0;    // the wing's own grey from lit pixels this deep ...
constexpr double kCapHalfWidthPx = 5.0;  // ... and at most this far across d
constexpr float kNoiseCoverage = 0.05f;  // lower coverage is sensor noise on the background

}  // namespace

cv::Rect PixelWindow(const cv::Mat& image, const Eigen::Vector2d& center_uv, int half) {
  const int cx = static_cast<int>(std::lround(center_uv.x() - 1)),
            cy = static_cast<int>(std::lround(center_uv.y() - 1));
  return cv::Rect(cx - half, cy - half, 2 * half + 1, 2 * half + 1) & cv::Rect(0, 0, image.cols, image.rows);
}

std::optional<Eigen::Vector2d> FindWingtip(const WingtipImage& image, const Eigen::Vector2d& center_uv, int search_half,
                                           const Eigen::Vector2d& body_uv, double threshold_fraction) {
  const cv::Mat& grey = *image.grey;
  const cv::Rect window = PixelWindow(grey, center_uv, search_half);
  const float threshold = image.background + static_cast<float>(threshold_fraction) * (image.peak - image.background);
  double farthest = -1;
  Eigen::Vector2d farthest_uv = Eigen::Vector2d::Zero();
  for (int y = window.y; y < window.y + window.height; ++y) {
    const float* row = grey.ptr<float>(y);
    for (int x = window.x; x < window.x + window.width; ++x) {
      if (row[x] <= threshold) continue;
      const double r = (ToDltdv(x, y) - body_uv).norm();
      if (r > farthest) {
        farthest = r;
        farthest_uv = ToDltdv(x, y);
      }
    }
  }
  if (farthest <= 0) return std::nullopt;
  const Eigen::Vector2d d = (farthest_uv - body_uv) / farthest, across(-d.y(), d.x());

  std::vector<float> inside;
  for (int y = window.y; y < window.y + window.height; ++y) {
    const float* row = grey.ptr<float>(y);
    for (int x = window.x; x < window.x + window.width; ++x) {
      if (row[x] <= threshold) continue;
      const Eigen::Vector2d rel = ToDltdv(x, y) - farthest_uv;
      const double s = rel.dot(d);
      const bool on_border =
          x == window.x || y == window.y || x == window.x + window.width - 1 || y == window.y + window.height - 1;
      if (s > -kCapDepthPx - 0.5) {
        if (on_border) return std::nullopt;  // the wing runs out of the window: not its tip
      } else if (s > -kLevelDepthPx && std::abs(rel.dot(across)) < kCapHalfWidthPx) {
        inside.push_back(row[x]);
      }
    }
  }
  float level = image.peak;
  if (inside.size() >= 3) {
    std::nth_element(inside.begin(), inside.begin() + static_cast<long>(inside.size() / 2), inside.end());
    level = inside[inside.size() / 2];
  }
  if (!(level > threshold)) return std::nullopt;

  // Coverage moments over the cap s ≥ s₀ (s measured from the farthest lit pixel's centre).
  double mass = 0, s_sum = 0, across_sum = 0;
  const cv::Rect cap = PixelWindow(grey, farthest_uv, static_cast<int>(kCapHalfWidthPx) + 1);
  for (int y = cap.y; y < cap.y + cap.height; ++y) {
    const float* row = grey.ptr<float>(y);
    for (int x = cap.x; x < cap.x + cap.width; ++x) {
      const Eigen::Vector2d rel = ToDltdv(x, y) - farthest_uv;
      const double s = rel.dot(d), a = rel.dot(across);
      if (s < -kCapDepthPx - 0.5 || std::abs(a) > kCapHalfWidthPx) continue;
      float w = std::clamp((row[x] - image.background) / (level - image.background), 0.0f, 1.0f);
      if (w < kNoiseCoverage) continue;
      // The part of the pixel beyond s₀ (as if its extent along d were one pixel): a hard cut at
      // pixel centres would sample the cap's widest row by the pixel grid.
      w *= static_cast<float>(std::clamp(s + kCapDepthPx + 0.5, 0.0, 1.0));
      mass += w;
      s_sum += w * s;
      across_sum += w * a;
    }
  }
  if (mass <= 0) return std::nullopt;
  const double s_tip = -kCapDepthPx + 2.5 * (s_sum / mass + kCapDepthPx);
  return Eigen::Vector2d(farthest_uv + s_tip * d + (across_sum / mass) * across);
}

}  // namespace hoverlab
