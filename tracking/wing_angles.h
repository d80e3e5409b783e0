// The wing's positional (stroke) angle φ and elevation θ in the stroke-plane frame, per frame,
// for later fits of wing kinematics.
//
// The hinge is not digitized, so it is estimated: in the body frame (x_b from abdomen tip to
// head, y_b = Z × x_b horizontal to the left, z_b = x_b × y_b; i.e. no roll), a rigid wing's tip
// stays on a sphere about the hinge, and the linear least-squares sphere through the tip
// positions, |p − c|² = R², gives the hinge c and the tip radius R.
//
// The stroke-plane frame at time t (lab axes X forward, Y left, Z up; β(t) from the spline):
// stroke direction d = (cos β, 0, sin β), normal n = (−sin β, 0, cos β), span axis ±Y. With r the
// hinge→tip vector,  φ = atan2(r·d, ±r·Y)  (0 with the wing straight out sideways, positive
// forward) and θ = asin(r·n / |r|) (positive above the plane).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace hoverlab {

// Body frame from the body axis (abdomen→head) in the lab: rows x_b, y_b, z_b.
Eigen::Matrix3d BodyFromLab(const Eigen::Vector3d& abdomen_to_head_in_lab);

struct HingeFit {
  Eigen::Vector3d hinge_in_body = Eigen::Vector3d::Zero();  // relative to the abdomen tip
  double tip_radius = 0;
  double rms_misfit = 0;  // RMS of |p − c| − R
  bool ok = false;        // enough frames and a well-conditioned fit
};

// TIP, ABDOMEN, HEAD in the lab frame per frame (NaN where missing).
HingeFit FitHinge(const std::vector<Eigen::Vector3d>& tip, const std::vector<Eigen::Vector3d>& abdomen,
                  const std::vector<Eigen::Vector3d>& head);

struct WingAngles {
  double positional_rad;
  double elevation_rad;
};

// SIDE = +1 for the left wing, −1 for the right one.
WingAngles ComputeWingAngles(const Eigen::Vector3d& tip_in_lab, const Eigen::Vector3d& hinge_in_lab,
                             double stroke_plane_rad, double side);

}  // namespace hoverlab
