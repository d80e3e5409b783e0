// Calibrating one camera from a known object (DLTdv's DLTcal, easyWand's dlt_computeCoefficients).
// Each object point (X, Y, Z) seen at (u, v) gives two rows of a linear system in L1..L11,
//
//   [X Y Z 1 0 0 0 0 −uX −uY −uZ] · L = u
//   [0 0 0 0 X Y Z 1 −vX −vY −vZ] · L = v,
//
// solved in the least-squares sense (QR, like MATLAB's linsolve). The linear solution minimises an
// algebraic error; an optional refinement (Ceres, Levenberg–Marquardt) then minimises the
// reprojection error itself. At least 6 points are needed and they must not lie in one plane:
// a planar object leaves the 11 parameters undetermined (a 2D DLT would be the right model).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "calib/dlt.h"

namespace hoverlab {

struct CalibrationOptions {
  bool refine = false;  // minimise reprojection error after the linear solve
  // A point is flagged as an outlier when its reprojection error exceeds outlier_sigmas × σ̂,
  // σ̂ the per-coordinate noise estimated robustly from the median error (for Gaussian noise the
  // error is Rayleigh-distributed with median σ√(2 ln 2)), and also exceeds outlier_floor_px.
  double outlier_sigmas = 3.5;
  double outlier_floor_px = 0.5;
  // Relative thickness (smallest/largest spread of the points) below which the object is planar.
  double coplanar_tolerance = 1e-6;

  void Check() const;  // throws InputError for values out of range
};

struct CalibrationResult {
  DltCamera camera;
  int points_used = 0;                  // object points with both image coordinates
  // DLTdv's error: sqrt(Σ(du² + dv²) / (2N)), an RMS per image coordinate, in pixels.
  double rms_per_coordinate_px = 0;
  std::vector<double> point_error_px;  // |(du, dv)| per object point; NaN where not seen
  std::vector<bool> outlier;           // per object point
  bool refined = false;
  std::string refinement_report;  // Ceres' termination, or "not refined"
};

// OBJECT: N×3 lab points. IMAGE: N×2 image points, NaN where the camera did not see the point.
// Throws InputError (without a file name; the caller adds it) when fewer than 6 points are seen,
// when they are coplanar or collinear, or when the system is rank-deficient.
CalibrationResult CalibrateCamera(const std::vector<Eigen::Vector3d>& object,
                                  const std::vector<Eigen::Vector2d>& image,
                                  const CalibrationOptions& options = {});

// The DLTdv reprojection statistics of CAMERA against known points (NaN rows skipped).
void ComputeCalibrationErrors(const std::vector<Eigen::Vector3d>& object,
                              const std::vector<Eigen::Vector2d>& image,
                              const CalibrationOptions& options, CalibrationResult* result);

}  // namespace hoverlab
