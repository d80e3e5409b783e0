// Reconstructing a whole trial: every point in every frame from the cameras that saw it, after
// the optional lens undistortion and subframe interpolation, with DLTdv8's residuals.
#pragma once

#include <optional>
#include <vector>

#include "calib/distortion.h"
#include "calib/dlt.h"
#include "calib/point_tracks.h"
#include "calib/triangulation.h"

namespace hoverlab {

struct ReconstructionOptions {
  TriangulationOptions triangulation;
  // One per camera; points are undistorted before triangulation. Empty: no distortion model.
  std::vector<CameraProfile> profiles;
  // offsets[frame][camera] (ReadFrameOffsets); empty: none. Applied after undistortion.
  std::vector<std::vector<double>> frame_offsets;
};

// The image points the DLT sees: undistorted, then interpolated to the reference camera's time.
PointTracks2d PrepareImagePoints(const PointTracks2d& tracks, const ReconstructionOptions& options);

// Asserts that CAMERAS and TRACKS agree on the camera count (the caller checks user files).
PointTracks3d Reconstruct(const std::vector<DltCamera>& cameras, const PointTracks2d& tracks,
                          const ReconstructionOptions& options = {});

}  // namespace hoverlab
