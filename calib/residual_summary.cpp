#include "calib/residual_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hoverlab {

DistributionStats Describe(std::vector<double> values) {
  std::erase_if(values, [](double v) { return std::isnan(v); });
  DistributionStats stats;
  stats.count = static_cast<int>(values.size());
  if (values.empty()) {
    stats.median = stats.p95 = stats.max = std::numeric_limits<double>::quiet_NaN();
    return stats;
  }
  std::sort(values.begin(), values.end());
  auto quantile = [&](double q) {
    const double position = q * static_cast<double>(values.size() - 1);
    const auto below = static_cast<std::size_t>(std::floor(position));
    const std::size_t above = std::min(below + 1, values.size() - 1);
    const double w = position - static_cast<double>(below);
    return (1 - w) * values[below] + w * values[above];
  };
  stats.median = quantile(0.5);
  stats.p95 = quantile(0.95);
  stats.max = values.back();
  return stats;
}

ReconstructionSummary SummarizeReconstruction(const std::vector<DltCamera>& cameras, const PointTracks2d& image_points,
                                              const PointTracks3d& reconstruction) {
  ReconstructionSummary summary;
  std::vector<std::vector<double>> camera_errors(cameras.size());
  for (int p = 0; p < reconstruction.num_points(); ++p) {
    PointSummary point;
    point.name = reconstruction.point_names[p];
    std::vector<double> residuals;
    long cameras_total = 0;
    for (int f = 0; f < reconstruction.num_frames; ++f) {
      const std::size_t i = reconstruction.index(f, p);
      bool seen_anywhere = false;
      for (int c = 0; c < image_points.num_cameras; ++c) {
        const Eigen::Vector2d& uv = image_points.at(f, p, c);
        if (std::isnan(uv.x()) || std::isnan(uv.y())) continue;
        seen_anywhere = true;
        if (reconstruction.cameras_used[i] >= 2 && reconstruction.x_in_lab[i].allFinite()) {
          camera_errors[c].push_back((cameras[c].Project(reconstruction.x_in_lab[i]) - uv).norm());
        }
      }
      point.frames += seen_anywhere ? 1 : 0;
      if (std::isfinite(reconstruction.residual_px[i])) {
        ++point.frames_reconstructed;
        cameras_total += reconstruction.cameras_used[i];
        residuals.push_back(reconstruction.residual_px[i]);
      }
    }
    point.mean_cameras_used =
        point.frames_reconstructed ? static_cast<double>(cameras_total) / point.frames_reconstructed : 0.0;
    point.residual_px = Describe(std::move(residuals));
    summary.points.push_back(std::move(point));
  }
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    CameraSummary camera;
    camera.camera = static_cast<int>(c + 1);
    camera.observations = static_cast<int>(camera_errors[c].size());
    camera.reprojection_error_px = Describe(std::move(camera_errors[c]));
    summary.cameras.push_back(std::move(camera));
  }
  return summary;
}

}  // namespace hoverlab
