// The camera arrangement of the study's experiments: six cameras in three orthogonal pairs (side,
// front and bottom views, the two cameras of a pair 30° apart for stereo), all aimed at the hover
// point, and the calibration frame they are calibrated with.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "calib/dlt.h"
#include "calib/pinhole.h"

namespace hoverlab {

struct CameraRigSpec {
  int width_px = 256, height_px = 256;
  double distance_m = 0.35;       // from the aim point
  double field_of_view_m = 0.14;  // the width seen at the aim point
  Eigen::Vector3d aim_in_lab = Eigen::Vector3d::Zero();
};

std::vector<PinholeCamera> SixCameraRig(const CameraRigSpec& spec);

// The calibration frame: a 4 × 4 × 3 grid of markers, 30 mm apart, centred on CENTER.
std::vector<Eigen::Vector3d> CalibrationFramePoints(const Eigen::Vector3d& center);

}  // namespace hoverlab
