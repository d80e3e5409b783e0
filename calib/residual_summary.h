// The diagnostics a user reads after a reconstruction: per point, the distribution of DLT
// residuals and how many cameras saw it; per camera, the distribution of its reprojection errors
// (how far its digitized points lie from where the triangulated point projects), which singles
// out a camera with a bad calibration or a mis-digitized track.
#pragma once

#include <string>
#include <vector>

#include "calib/dlt.h"
#include "calib/point_tracks.h"

namespace hoverlab {

struct DistributionStats {
  int count = 0;
  double median = 0;  // NaN when count == 0
  double p95 = 0;     // 95th percentile, linear interpolation between order statistics
  double max = 0;
};

// NaN entries are skipped.
DistributionStats Describe(std::vector<double> values);

struct PointSummary {
  std::string name;
  int frames = 0;              // frames with the point in at least one camera
  int frames_reconstructed = 0;  // frames with two or more cameras
  double mean_cameras_used = 0;  // over reconstructed frames
  DistributionStats residual_px;
};

struct CameraSummary {
  int camera = 0;  // 1-based
  int observations = 0;  // digitized points that went into a reconstructed point
  DistributionStats reprojection_error_px;
};

struct ReconstructionSummary {
  std::vector<PointSummary> points;
  std::vector<CameraSummary> cameras;
};

// IMAGE_POINTS are those the DLT saw (after undistortion and offsets).
ReconstructionSummary SummarizeReconstruction(const std::vector<DltCamera>& cameras, const PointTracks2d& image_points,
                                              const PointTracks3d& reconstruction);

}  // namespace hoverlab
