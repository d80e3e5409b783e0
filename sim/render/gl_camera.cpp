#include "sim/render/gl_camera.h"

#include <Eigen/Geometry>

#include "calib/pinhole.h"

namespace hoverlab {

GlCamera GlCameraFromDlt(const DltCamera& camera, int width_px, int height_px, const Eigen::Vector3d& scene_center,
                         double near_fraction, double far_fraction) {
  Eigen::Matrix<double, 3, 4> P = camera.ProjectionMatrix();
  const double center_depth = P.row(2).dot(scene_center.homogeneous());
  if (center_depth < 0) P = -P;  // the same camera; now p₃·X > 0 in front of it
  const double depth = std::abs(center_depth);
  const double d_near = near_fraction * depth, d_far = far_fraction * depth;
  const double W = width_px, H = height_px;
  GlCamera gl;
  gl.width_px = width_px;
  gl.height_px = height_px;
  gl.clip_from_lab.row(0) = (2 / W) * P.row(0) - (1 + 1 / W) * P.row(2);
  gl.clip_from_lab.row(1) = (1 + 1 / H) * P.row(2) - (2 / H) * P.row(1);
  const double alpha = (d_far + d_near) / (d_far - d_near), beta = -2 * d_far * d_near / (d_far - d_near);
  gl.clip_from_lab.row(2) = alpha * P.row(2) + beta * Eigen::RowVector4d(0, 0, 0, 1);
  gl.clip_from_lab.row(3) = P.row(2);
  gl.center_in_lab = PinholeFromDlt(camera).center_in_lab;
  return gl;
}

Eigen::Vector2d GlProjectToPixel(const GlCamera& camera, const Eigen::Vector3d& x) {
  const Eigen::Vector4d clip = camera.clip_from_lab * x.homogeneous();
  const double x_window = (clip.x() / clip.w() + 1) * camera.width_px / 2;
  const double y_window = (clip.y() / clip.w() + 1) * camera.height_px / 2;
  return {x_window + 0.5, camera.height_px - y_window + 0.5};
}

}  // namespace hoverlab
