// Experiment beside simulation (the study's Fig. 14): the simulated moth placed in a trial's
// calibration frame and rendered through the trial's own calibrated cameras, so that a video frame
// from camera k and the simulation seen by camera k can stand side by side, pixel for pixel.
#pragma once

#include <Eigen/Core>

#include "calib/dlt.h"
#include "sim/render/grey_image.h"
#include "sim/render/moth_scene.h"
#include "sim/render/osmesa_renderer.h"

namespace hoverlab {

// Where the model's lab frame (DESIGN.md §3: X forward, Y left, Z up, the hinge at its origin at
// the start) sits in a trial's calibration frame.
struct LabPlacement {
  Eigen::Matrix3d calibration_from_lab = Eigen::Matrix3d::Identity();  // columns: lab X, Y, Z
  Eigen::Vector3d origin_in_calibration = Eigen::Vector3d::Zero();
};

// The placement whose rotation is the trial's lab frame and whose origin puts the model's head and
// abdomen tip at POSE where MEASURED_HEAD and MEASURED_ABDOMEN are (the mean of the two offsets:
// least squares for the translation alone).
LabPlacement PlaceOnMeasuredPoints(const MothModel& model, const MothPose& pose,
                                   const Eigen::Matrix3d& calibration_from_lab, const Eigen::Vector3d& measured_head,
                                   const Eigen::Vector3d& measured_abdomen);

// SCENE (in the model's lab frame) moved into the calibration frame.
Scene PlaceScene(const Scene& scene, const LabPlacement& placement);

// The moth at POSE through CAMERA (DLT in top-left pixels) into an image of RENDERER's size.
GreyImage RenderThroughCamera(OsmesaRenderer* renderer, const MothModel& model, const MothMeshes& meshes,
                              const MothPose& pose, const LabPlacement& placement, const DltCamera& camera,
                              int width_px, int height_px);

// LEFT and RIGHT next to each other with a GAP_PX white column between; heights may differ (the
// smaller is padded with black at the bottom).
GreyImage SideBySide(const GreyImage& left, const GreyImage& right, int gap_px = 4);

// The fraction of pixels that differ from the image's most common grey by more than 8 levels:
// 0 for a blank image.
double NonBlankFraction(const GreyImage& image);

}  // namespace hoverlab
