// The stroke-plane angle β (DESIGN.md §3). For each half-stroke, v joins the wingtip at the
// start and at the end of the half-stroke; v is turned to point anteriorly (v·X ≥ 0 in the lab),
// and β is its angle with the horizontal plane, positive when its anterior end is higher:
//
//   β = asin(v_Z / |v|).
//
// Left and right wings are averaged where both have the half-stroke; β is attached to the
// half-stroke's midpoint time and interpolated between midpoints with a cubic spline (GSL's
// natural cubic spline; MATLAB's `spline` uses not-a-knot ends instead, which differs only
// within the first and last interval). Outside the first and last midpoint β is NaN: no
// extrapolation.
#pragma once

#include <gsl/gsl_interp.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "tracking/half_strokes.h"

namespace hoverlab {

// TIP_START, TIP_END in the lab frame.
double StrokePlaneAngle(const Eigen::Vector3d& tip_start_in_lab, const Eigen::Vector3d& tip_end_in_lab);

struct MeanHalfStroke {
  StrokeKind kind = StrokeKind::kDownstroke;
  double start_s = 0, mid_s = 0, end_s = 0;  // averaged over the wings present
  double stroke_plane_rad = 0;
  int wings = 0;         // 1 or 2
  bool bridged = false;  // a reversal of it was fitted over gap-filled frames
};

// Pairs each left half-stroke with the right one of the same kind whose midpoint is within a
// quarter of a wingbeat (PERIOD_S) of it, and averages; unpaired half-strokes stand alone. Angles of
// LEFT and RIGHT are computed from their reversal tip positions after LAB_FROM_CALIB.
std::vector<MeanHalfStroke> AverageWings(const std::vector<HalfStroke>& left, const std::vector<HalfStroke>& right,
                                         const Eigen::Matrix3d& lab_from_calib, double period_s);

// β(t) through the half-strokes' midpoints.
class StrokePlaneSpline {
 public:
  explicit StrokePlaneSpline(const std::vector<MeanHalfStroke>& half_strokes);
  double operator()(double time_s) const;  // NaN outside [first mid, last mid]
  bool empty() const { return times_.empty(); }

 private:
  std::vector<double> times_, angles_;
  std::shared_ptr<gsl_interp> interp_;
};

}  // namespace hoverlab
