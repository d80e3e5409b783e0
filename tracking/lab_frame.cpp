#include "tracking/lab_frame.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/input_error.h"

namespace hoverlab {

Eigen::Matrix3d LabFromCalib(const Eigen::Vector3d& up_in_calib, const Eigen::Vector3d& forward_in_calib) {
  if (!(up_in_calib.norm() > 0) || !up_in_calib.allFinite()) throw InputError("up: expected a non-zero vector");
  const Eigen::Vector3d z = up_in_calib.normalized();
  const Eigen::Vector3d horizontal = forward_in_calib - forward_in_calib.dot(z) * z;
  // Within ~0.6° of vertical the horizontal heading is meaningless.
  if (!(horizontal.norm() > 1e-2 * forward_in_calib.norm())) {
    throw InputError("forward: expected a vector with a horizontal component (it is parallel to up)");
  }
  const Eigen::Vector3d x = horizontal.normalized();
  Eigen::Matrix3d lab_from_calib;
  lab_from_calib.row(0) = x.transpose();
  lab_from_calib.row(1) = z.cross(x).transpose();
  lab_from_calib.row(2) = z.transpose();
  return lab_from_calib;
}

}  // namespace hoverlab
