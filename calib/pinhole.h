// A DLT camera described as a pinhole camera, the way DLTdv's DLTcameraPosition and the renderer
// need it. The 11 DLT parameters are exactly a projection matrix up to scale,
//
//   P ∝ K R [I | −C],   K = | f   s      u0 |
//                           | 0   f·a    v0 |
//                           | 0   0      1  |
//
// with C the camera centre in the lab (3), R = cam_from_lab (3), the principal point (u0, v0) (2),
// the principal distance f in pixels (1), and the two extra degrees of freedom the 11-parameter
// form carries beyond an ideal pinhole: the aspect ratio a and the skew s (2). R's rows are the
// camera axes in the lab: x along +u, y along +v, z the optical axis (OpenCV's convention, so
// OpenCV's rvec/tvec are Rodrigues(R) and −R C). P is split by an RQ decomposition with K's
// diagonal positive and det R = +1.
#pragma once

#include <Eigen/Core>

#include "calib/dlt.h"

namespace hoverlab {

struct PinholeCamera {
  Eigen::Vector3d center_in_lab = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cam_from_lab = Eigen::Matrix3d::Identity();
  Eigen::Vector2d principal_point_px = Eigen::Vector2d::Zero();
  double principal_distance_px = 0;
  double aspect_ratio = 1;  // f_v / f_u
  double skew_px = 0;       // K(0,1)

  Eigen::Matrix3d K() const;
  // The optical axis in the lab (the direction in which depth grows).
  Eigen::Vector3d optical_axis_in_lab() const { return cam_from_lab.row(2).transpose(); }
  Eigen::Vector3d cam_from_lab_translation() const { return -cam_from_lab * center_in_lab; }
};

// Throws InputError when the left 3×3 block of P is singular (no finite camera centre).
PinholeCamera PinholeFromDlt(const DltCamera& dlt);

// Asserts that the lab origin is not on the camera's principal plane (a DLT cannot express it).
DltCamera DltFromPinhole(const PinholeCamera& pinhole);

// A camera at CENTER looking at TARGET, its image "up" (−v) as close to UP_HINT as it can be.
PinholeCamera AimPinhole(const Eigen::Vector3d& center, const Eigen::Vector3d& target, const Eigen::Vector3d& up_hint,
                         double f_px, const Eigen::Vector2d& principal_point_px);

}  // namespace hoverlab
