// A DLT camera as an OpenGL projection. The DLT's 3×4 matrix P maps the lab to image pixels
// (DLTdv8 convention: top-left origin, v down, pixel centres at 1..W, 1..H); OpenGL wants clip
// coordinates whose perspective division gives window coordinates (origin bottom-left, pixel
// centres at 0.5..W−0.5). With P's rows p₁, p₂, p₃ (signed so that p₃·X > 0 in front),
//
//   x_clip = (2/W) p₁·X − (1 + 1/W) p₃·X       → x_window = u − 1/2
//   y_clip = (1 + 1/H) p₃·X − (2/H) p₂·X       → y_window = H − v + 1/2
//   z_clip = α p₃·X + β,  w_clip = p₃·X         (α, β put p₃·X ∈ [d_near, d_far] on [−1, 1])
//
// so a lab point lands exactly where the DLT projects it: the projection is P itself, not a
// pinhole fitted to it (the pinhole conversion still gives the camera centre for shading).
#pragma once

#include <Eigen/Core>

#include "calib/dlt.h"

namespace hoverlab {

struct GlCamera {
  Eigen::Matrix4d clip_from_lab = Eigen::Matrix4d::Identity();
  int width_px = 0, height_px = 0;
  Eigen::Vector3d center_in_lab = Eigen::Vector3d::Zero();
};

// SCENE_CENTER sets the sign of P and the depth range: [NEAR_FRACTION, FAR_FRACTION] × its depth.
GlCamera GlCameraFromDlt(const DltCamera& camera, int width_px, int height_px, const Eigen::Vector3d& scene_center,
                         double near_fraction = 0.25, double far_fraction = 4.0);

// Where the GL projection puts X, in DLTdv pixel coordinates (the inverse of the map above).
Eigen::Vector2d GlProjectToPixel(const GlCamera& camera, const Eigen::Vector3d& x_in_lab);

}  // namespace hoverlab
