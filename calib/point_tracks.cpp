#include "calib/point_tracks.h"

#include <limits>

namespace hoverlab {

void PointTracks2d::Resize(int frames) {
  num_frames = frames;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  uv_px.assign(static_cast<std::size_t>(frames) * point_names.size() * num_cameras, Eigen::Vector2d(nan, nan));
}

void PointTracks3d::Resize(int frames) {
  num_frames = frames;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = static_cast<std::size_t>(frames) * point_names.size();
  x_in_lab.assign(n, Eigen::Vector3d::Constant(nan));
  residual_px.assign(n, nan);
  cameras_used.assign(n, 0);
}

}  // namespace hoverlab
