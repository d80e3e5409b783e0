#include "sim/render/camera_rig.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace hoverlab {

std::vector<PinholeCamera> SixCameraRig(const CameraRigSpec& spec) {
  const double f = spec.width_px * spec.distance_m / spec.field_of_view_m;
  const Eigen::Vector2d principal_point(0.5 * (spec.width_px + 1), 0.5 * (spec.height_px + 1));
  const double half = 15.0 * std::numbers::pi / 180;  // each pair spans 30°
  struct View {
    Eigen::Vector3d direction, swing_axis, up;
  };
  // From the moth's right side, from the front, from below (looking up).
  const View views[3] = {{-Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()},
                         {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()},
                         {-Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX()}};
  std::vector<PinholeCamera> cameras;
  for (const View& view : views) {
    for (double sign : {-1.0, 1.0}) {
      const Eigen::Vector3d direction = Eigen::AngleAxisd(sign * half, view.swing_axis) * view.direction;
      cameras.push_back(AimPinhole(spec.aim_in_lab + spec.distance_m * direction, spec.aim_in_lab, view.up, f, principal_point));
    }
  }
  return cameras;
}

std::vector<Eigen::Vector3d> CalibrationFramePoints(const Eigen::Vector3d& center) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 3; ++k) points.push_back(center + 0.03 * Eigen::Vector3d(i - 1.5, j - 1.5, k - 1.0));
  return points;
}

}  // namespace hoverlab
