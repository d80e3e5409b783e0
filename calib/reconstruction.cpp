#include "calib/reconstruction.h"

#include <cassert>

#include "calib/frame_offsets.h"

namespace hoverlab {

PointTracks2d PrepareImagePoints(const PointTracks2d& tracks, const ReconstructionOptions& options) {
  PointTracks2d prepared = tracks;
  if (!options.profiles.empty()) {
    assert(static_cast<int>(options.profiles.size()) == tracks.num_cameras);
    for (int f = 0; f < prepared.num_frames; ++f) {
      for (int p = 0; p < prepared.num_points(); ++p) {
        for (int c = 0; c < prepared.num_cameras; ++c) {
          prepared.at(f, p, c) = options.profiles[c].Undistort(prepared.at(f, p, c));
        }
      }
    }
  }
  if (!options.frame_offsets.empty()) prepared = ApplySubframeOffsets(prepared, options.frame_offsets);
  return prepared;
}

PointTracks3d Reconstruct(const std::vector<DltCamera>& cameras, const PointTracks2d& tracks,
                          const ReconstructionOptions& options) {
  assert(static_cast<int>(cameras.size()) == tracks.num_cameras);
  const PointTracks2d prepared =
      options.profiles.empty() && options.frame_offsets.empty() ? tracks : PrepareImagePoints(tracks, options);
  PointTracks3d result;
  result.point_names = tracks.point_names;
  result.Resize(tracks.num_frames);
  const std::size_t num_cameras = cameras.size();
  for (int f = 0; f < tracks.num_frames; ++f) {
    for (int p = 0; p < tracks.num_points(); ++p) {
      const std::span<const Eigen::Vector2d> uv(&prepared.at(f, p, 0), num_cameras);
      const TriangulatedPoint point = Triangulate(cameras, uv, options.triangulation);
      const std::size_t i = result.index(f, p);
      result.x_in_lab[i] = point.x_in_lab;
      result.residual_px[i] = point.residual_px;
      result.cameras_used[i] = point.cameras_used;
    }
  }
  return result;
}

}  // namespace hoverlab
