// Triangulating one point from two or more DLT cameras (DLTdv's dlt_reconstruct). Each camera
// that saw the point at (u, v) contributes two linear equations in X = (X, Y, Z),
//
//   [u L9 − L1,  u L10 − L2,  u L11 − L3] · X = L4 − u
//   [v L9 − L5,  v L10 − L6,  v L11 − L7] · X = L8 − v,
//
// solved in the least-squares sense. The residual is DLTdv8's (dlt_reconstruct_v2):
// sqrt(Σ_cameras (du² + dv²) / (2n − 3)) in pixels, n the cameras used, du, dv the reprojection
// errors; 2n − 3 are the degrees of freedom left after fitting three coordinates. An optional
// Gauss–Newton refinement minimises the reprojection error instead of the algebraic one. Fewer than
// two cameras give NaN for the point and the residual, never 0.
#pragma once

#include <Eigen/Core>
#include <span>

#include "calib/dlt.h"

namespace hoverlab {

struct TriangulationOptions {
  bool refine = false;          // Gauss–Newton on the reprojection error after the linear solve
  int max_refine_iterations = 10;
};

struct TriangulatedPoint {
  Eigen::Vector3d x_in_lab;  // NaN when cameras_used < 2
  double residual_px;        // NaN when cameras_used < 2
  int cameras_used = 0;
};

// UV_PX[c] is the point in camera c (NaN coordinates where camera c did not see it).
TriangulatedPoint Triangulate(std::span<const DltCamera> cameras, std::span<const Eigen::Vector2d> uv_px,
                              const TriangulationOptions& options = {});

}  // namespace hoverlab
