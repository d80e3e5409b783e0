// Stroke reversals and half-strokes of one wing from its tip trajectory relative to the body.
//
// The tip's position relative to the body centre (midway between head and abdomen tip) is
// projected on its principal direction of motion, the stroke direction e₁ (the first principal
// axis of the relative positions, oriented towards the head):  s(t) = (r(t) − r̄)·e₁. Stroke
// reversals are the extrema of s. They are found lobe by lobe: s crosses ±h (hysteresis h, a
// fraction of the stroke amplitude) between reversals, so noise near the reversal cannot split
// one extremum into two. Each extremum is refined to sub-frame time by the vertex of a
// least-squares parabola through the samples within ±w frames (w ≈ T/12), and the tip position
// at that time by the same local quadratic fit of each coordinate, which also averages digitizing
// noise. A downstroke moves the tip anteriorly (s increasing), an upstroke posteriorly.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hoverlab {

enum class Wing { kLeft, kRight };
enum class StrokeKind { kDownstroke, kUpstroke };
const char* WingName(Wing wing);
const char* StrokeKindName(StrokeKind kind);

struct Reversal {
  double time_s = 0;
  Eigen::Vector3d tip_in_calib;  // the fitted tip position at time_s
  bool anterior = false;         // a maximum of s: the end of a downstroke
  bool bridged = false;          // the fit window contained bridged (gap-filled) frames
};

struct HalfStroke {
  Wing wing = Wing::kLeft;
  StrokeKind kind = StrokeKind::kDownstroke;
  Reversal start, end;
  double mid_s() const { return 0.5 * (start.time_s + end.time_s); }
};

struct HalfStrokeOptions {
  double hysteresis_fraction = 0.25;  // h as a fraction of the half amplitude of s
  int fit_half_window_frames = 0;     // w; 0 chooses ≈ T/12 from the detected period
  void Check() const;
};

struct WingStrokes {
  Wing wing = Wing::kLeft;
  std::vector<Reversal> reversals;
  std::vector<HalfStroke> half_strokes;  // consecutive reversals in one unbroken stretch of data
  double wingbeat_hz = 0;                // NaN when fewer than three reversals were found
  Eigen::Vector3d stroke_direction_in_calib = Eigen::Vector3d::Zero();
};

// TIP and BODY_CENTRE per frame (NaN where missing; short gaps already bridged, flagged in
// BRIDGED). BODY_AXIS_HINT is a vector pointing roughly towards the head, to orient e₁.
WingStrokes DetectHalfStrokes(Wing wing, const std::vector<Eigen::Vector3d>& tip,
                              const std::vector<bool>& bridged, const std::vector<Eigen::Vector3d>& body_centre,
                              const Eigen::Vector3d& body_axis_hint, double frame_rate_hz,
                              const HalfStrokeOptions& options = {});

}  // namespace hoverlab
