// The lab frame of DESIGN.md §3 from a calibration frame's arbitrary axes: Z against gravity (the
// trial's up vector), X the horizontal part of the forward vector (where the moth's head points
// at the start), Y = Z × X to the moth's left. Kinematics rotates into it first.
#pragma once

#include <Eigen/Core>

namespace hoverlab {

// Rows are the lab axes written in calibration coordinates: x_in_lab = lab_from_calib · x_in_calib.
// Throws InputError when UP is zero or FORWARD is (nearly) parallel to it.
Eigen::Matrix3d LabFromCalib(const Eigen::Vector3d& up_in_calib, const Eigen::Vector3d& forward_in_calib);

}  // namespace hoverlab
