#include "sim/render/replay_views.h"

#include <algorithm>
#include <array>
#include <cstdlib>

#include "sim/render/gl_camera.h"

namespace hoverlab {

LabPlacement PlaceOnMeasuredPoints(const MothModel& model, const MothPose& pose,
                                   const Eigen::Matrix3d& calibration_from_lab, const Eigen::Vector3d& measured_head,
                                   const Eigen::Vector3d& measured_abdomen) {
  const MothPoints points = ComputeMothPoints(model, pose);
  LabPlacement placement;
  placement.calibration_from_lab = calibration_from_lab;
  placement.origin_in_calibration = 0.5 * ((measured_head - calibration_from_lab * points.head) +
                                           (measured_abdomen - calibration_from_lab * points.abdomen_tip));
  return placement;
}

Scene PlaceScene(const Scene& scene, const LabPlacement& placement) {
  Scene placed = scene;
  const Eigen::Matrix3d& R = placement.calibration_from_lab;
  for (SceneObject& object : placed.objects) {
    object.lab_from_mesh = R * object.lab_from_mesh;
    object.translation_m = R * object.translation_m + placement.origin_in_calibration;
  }
  for (auto& line : placed.polylines) {
    for (Eigen::Vector3d& p : line) p = R * p + placement.origin_in_calibration;
  }
  return placed;
}

GreyImage RenderThroughCamera(OsmesaRenderer* renderer, const MothModel& model, const MothMeshes& meshes,
                              const MothPose& pose, const LabPlacement& placement, const DltCamera& camera,
                              int width_px, int height_px) {
  const Scene scene = PlaceScene(BuildMothScene(model, meshes, pose), placement);
  const Eigen::Vector3d center = placement.calibration_from_lab * pose.hinge_in_lab + placement.origin_in_calibration;
  return renderer->Render(scene, GlCameraFromDlt(camera, width_px, height_px, center));
}

GreyImage SideBySide(const GreyImage& left, const GreyImage& right, int gap_px) {
  GreyImage out;
  out.width = left.width + gap_px + right.width;
  out.height = std::max(left.height, right.height);
  out.pixels.assign(static_cast<std::size_t>(out.width) * out.height, 0);
  for (int y = 0; y < out.height; ++y) {
    std::uint8_t* row = out.pixels.data() + static_cast<std::size_t>(y) * out.width;
    if (y < left.height) std::copy_n(left.pixels.data() + static_cast<std::size_t>(y) * left.width, left.width, row);
    std::fill_n(row + left.width, gap_px, std::uint8_t{255});
    if (y < right.height) {
      std::copy_n(right.pixels.data() + static_cast<std::size_t>(y) * right.width, right.width,
                  row + left.width + gap_px);
    }
  }
  return out;
}

double NonBlankFraction(const GreyImage& image) {
  if (image.pixels.empty()) return 0;
  std::array<long, 256> histogram{};
  for (std::uint8_t p : image.pixels) ++histogram[p];
  const int mode = static_cast<int>(std::max_element(histogram.begin(), histogram.end()) - histogram.begin());
  long differing = 0;
  for (std::uint8_t p : image.pixels) differing += std::abs(static_cast<int>(p) - mode) > 8 ? 1 : 0;
  return static_cast<double>(differing) / static_cast<double>(image.pixels.size());
}

}  // namespace hoverlab
