// The wingtip as the far end of the bright wing silhouette (DLTdv users click the same spot: the
// extreme of the wing seen from the body).
//
// In a window around the predicted tip, the foreground pixel farthest from the body centre gives
// the outward direction d and a first guess. Neither that pixel's centre (it is lit because the
// wing covers it, so the outline lies beyond it) nor the centroid of the outermost pixels (deeper
// still: the estimate this replaced sat 0.46 mm, about 0.85 px, inside the tip on the synthetic
// footage of tests/tracking/point_tracker_test.cpp) is the tip. With each pixel's coverage
// w = (grey − background)/(wing − background) clamped to [0, 1], the coverage-weighted mean s̄ of
// the distance along d over the cap s ≥ s₀ of a smooth convex outline (a parabola near its
// extreme: width ∝ √(s_tip − s)) lies 3/5 of the cap's depth inside the extreme,
//     s̄ = s_tip − (3/5)(s_tip − s₀)   ⇒   s_tip = s₀ + (5/2)(s̄ − s₀),
// and the weighted mean across d is the tip's lateral position (the cap is symmetric about it).
// The wing's own grey (full coverage) is the median of the lit pixels 2–5 px inside the tip; the
// pixels on the cut s = s₀ count with the part of them beyond it.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>

namespace hoverlab {

// Pixel centre (x, y), 0-based, in DLTdv pixels: (u, v) = (x + 1, y + 1).
inline Eigen::Vector2d ToDltdv(double x, double y) { return {x + 1, y + 1}; }

// The (2 HALF + 1)² pixels around the pixel nearest the DLTdv point CENTER_UV, clipped to IMAGE.
cv::Rect PixelWindow(const cv::Mat& image, const Eigen::Vector2d& center_uv, int half);

struct WingtipImage {
  const cv::Mat* grey = nullptr;  // CV_32F, in [0, 1]
  float background = 0;           // the background's grey
  float peak = 1;                 // a bright level (the frame's 99.9th percentile)
};

// CENTER_UV, BODY_UV in DLTdv pixels (the top-left pixel's centre at (1, 1)). Foreground is grey
// above background + THRESHOLD_FRACTION × (peak − background). Nothing when no foreground is in
// the (2 SEARCH_HALF + 1)² window or the silhouette's far end touches its border (the wing runs
// out of the window: that end is not its tip).
std::optional<Eigen::Vector2d> FindWingtip(const WingtipImage& image, const Eigen::Vector2d& center_uv, int search_half,
                                           const Eigen::Vector2d& body_uv, double threshold_fraction);

}  // namespace hoverlab
