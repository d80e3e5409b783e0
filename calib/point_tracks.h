// 2D and 3D point tracks as DLTdv stores them: one row per frame, for each point its image
// coordinates in every camera (xypts) or its lab coordinates (xyzpts). Missing values are NaN.
#pragma once

#include <Eigen/Core>
#include <cassert>
#include <string>
#include <vector>

namespace hoverlab {

// Image points of P named points in C cameras over F frames.
struct PointTracks2d {
  std::vector<std::string> point_names;
  int num_cameras = 0;
  int num_frames = 0;
  std::vector<Eigen::Vector2d> uv_px;  // index (frame × P + point) × C + camera

  int num_points() const { return static_cast<int>(point_names.size()); }
  void Resize(int frames);  // fills with NaN
  Eigen::Vector2d& at(int frame, int point, int camera) {
    assert(frame >= 0 && frame < num_frames && point >= 0 && point < num_points() && camera >= 0 &&
           camera < num_cameras);
    return uv_px[(static_cast<std::size_t>(frame) * point_names.size() + point) * num_cameras + camera];
  }
  const Eigen::Vector2d& at(int frame, int point, int camera) const {
    return const_cast<PointTracks2d*>(this)->at(frame, point, camera);
  }
};

// Lab points of P named points over F frames, with their DLT residuals and cameras used.
struct PointTracks3d {
  std::vector<std::string> point_names;
  int num_frames = 0;
  std::vector<Eigen::Vector3d> x_in_lab;  // index frame × P + point
  std::vector<double> residual_px;        // same index; NaN where not reconstructed
  std::vector<int> cameras_used;          // same index

  int num_points() const { return static_cast<int>(point_names.size()); }
  void Resize(int frames);  // fills with NaN and 0 cameras
  std::size_t index(int frame, int point) const {
    assert(frame >= 0 && frame < num_frames && point >= 0 && point < num_points());
    return static_cast<std::size_t>(frame) * point_names.size() + point;
  }
};

}  // namespace hoverlab
