// Lens distortion from a camera profile, the 12-column format that easyWand, Argus and DLTdv share
// (whitespace-separated, no header, one row per camera):
//
//   camNo  f  width  height  cx  cy  AR  k1  k2  t1  t2  k3
//
// Brown–Conrady, exactly OpenCV's model with (k1, k2, p1, p2, k3) = (k1, k2, t1, t2, k3): with
// x = (u − cx)/f, y = (v − cy)/f and r² = x² + y²,
//
//   x_d = x (1 + k1 r² + k2 r⁴ + k3 r⁶) + 2 t1 x y + t2 (r² + 2x²)
//   y_d = y (1 + k1 r² + k2 r⁴ + k3 r⁶) + t1 (r² + 2y²) + 2 t2 x y.
//
// Both easyWand and Argus use f for both axes; column 7 is easyWand's primary-camera flag and
// Argus ignores it, so we read it and do not use it as an aspect ratio. (cx, cy) are in the
// digitized points' frame (DLTdv8: top-left origin, first pixel centre at 1). Undistortion inverts
// the model by fixed-point iteration, as DLTdv and easyWand do, but to convergence rather than
// their fixed three iterations (which leaves up to a few hundredths of a pixel near the corners of
// strongly distorted lenses).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hoverlab {

struct CameraProfile {
  int camera_number = 0;  // as in the file, 1-based
  double f_px = 0;
  int width_px = 0, height_px = 0;
  double cx_px = 0, cy_px = 0;
  double column7 = 1;  // easyWand's primary flag (called AR in some documentation); unused
  double k1 = 0, k2 = 0, t1 = 0, t2 = 0, k3 = 0;

  bool HasDistortion() const { return k1 != 0 || k2 != 0 || t1 != 0 || t2 != 0 || k3 != 0; }
  Eigen::Vector2d Distort(const Eigen::Vector2d& undistorted_px) const;
  // NaN in, NaN out. Returns NaN where the iteration does not converge (far outside the image of a
  // strongly distorted lens, where the model folds over).
  Eigen::Vector2d Undistort(const Eigen::Vector2d& distorted_px) const;
};

// One profile per camera, ordered by camera number; throws InputError naming the file and line.
// NUM_CAMERAS > 0 requires exactly that many rows numbered 1..NUM_CAMERAS.
std::vector<CameraProfile> ReadCameraProfiles(const std::string& path, int num_cameras);
void WriteCameraProfiles(std::ostream& out, const std::vector<CameraProfile>& profiles);

}  // namespace hoverlab
