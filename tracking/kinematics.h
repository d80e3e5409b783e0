// Flight kinematics from the four digitized points of the study (head centre, abdomen tip, left
// and right wingtips): body pitch per frame, half-strokes of each wing, the stroke-plane angle per
// half-stroke and its spline, the stroke plane relative to the body, and the wings' positional
// and elevation angles. Conventions: DESIGN.md §3.
//
//   1. Rotate into the lab frame (up, forward); bridge short gaps (flagged).
//   2. Half-strokes of each wing (half_strokes.h) from the raw tip tracks; the wingbeat frequency.
//   3. Low-pass the head and abdomen tracks (smoothing.h; default cutoff: the wingbeat frequency)
//      and take θ_b = asin((head − abdomen)_Z / |head − abdomen|).
//   4. β per half-stroke, both wings averaged, spline through midpoints (stroke_plane.h); β − θ_b.
//   5. Hinge estimate and wing angles (wing_angles.h).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "tracking/half_strokes.h"
#include "tracking/stroke_plane.h"
#include "tracking/wing_angles.h"

namespace hoverlab {

// Bits of KinematicsFrame::flags, as written to kinematics.csv.
enum KinematicsFlag : unsigned {
  kBodyBridged = 1,         // head or abdomen gap-filled in this frame
  kLeftBridged = 2,         // left wingtip gap-filled
  kRightBridged = 4,        // right wingtip gap-filled
  kBodyMissing = 8,         // no body pitch (a gap too long to bridge)
  kStrokePlaneOutside = 16, // before the first or after the last half-stroke midpoint: β is NaN
  kOneWing = 32,            // the nearest half-stroke had only one wing
};

struct KinematicsOptions {
  double frame_rate_hz = 0;  // required
  Eigen::Vector3d up_in_calib = Eigen::Vector3d::UnitZ();
  // Default: the mean abdomen→head direction, projected on the horizontal, over the first wingbeat.
  std::optional<Eigen::Vector3d> forward_in_calib;
  int max_gap_frames = 5;        // longer gaps stay NaN
  double body_cutoff_hz = -1;    // head/abdomen low-pass; < 0: the wingbeat frequency; 0: off
  HalfStrokeOptions half_strokes;
  void Check() const;  // throws InputError
};

struct KinematicsFrame {
  double time_s = 0;
  double body_pitch_rad = 0;
  double stroke_plane_rad = 0;  // the spline; NaN outside the midpoints
  double positional_left_rad = 0, elevation_left_rad = 0;
  double positional_right_rad = 0, elevation_right_rad = 0;
  unsigned flags = 0;
};

struct Kinematics {
  Eigen::Matrix3d lab_from_calib = Eigen::Matrix3d::Identity();
  double wingbeat_hz = 0;
  double body_cutoff_hz = 0;  // as used
  std::vector<KinematicsFrame> frames;
  std::vector<HalfStroke> half_strokes;  // both wings, in time order, tips in calibration coordinates
  std::vector<double> half_stroke_plane_rad;  // β of each entry of half_strokes, one wing alone
  std::vector<MeanHalfStroke> mean_half_strokes;
  HingeFit hinge_left, hinge_right;  // hinge_in_body relative to the abdomen tip
  int gaps_bridged = 0;
  std::vector<std::string> warnings;
};

// Tracks in calibration coordinates, one entry per frame (NaN where missing). A wing whose
// track is empty is absent (one-winged analysis); HEAD and ABDOMEN are required. Throws
// InputError for an all-NaN wing or body track, or when no complete wingbeat is found.
Kinematics ComputeKinematics(const std::vector<Eigen::Vector3d>& head, const std::vector<Eigen::Vector3d>& abdomen,
                             const std::vector<Eigen::Vector3d>& wingtip_left,
                             const std::vector<Eigen::Vector3d>& wingtip_right, const KinematicsOptions& options);

}  // namespace hoverlab
