// A synthetic trial folder (DESIGN.md §4) with known truth: the moth flown by a pose function
// (a reduced-model simulation, in `hoverlab synth`), filmed by the six cameras of camera_rig.h at
// the trial's frame rate, together with everything a lab would have:
//
//   trial.json                      frame rate, frame count, cameras, point roles, up, forward
//   calibration/coefs.csv           DLT coefficients (full precision, or MATLAB's 5 digits)
//   calibration/frame.csv           the calibration frame (DLTcal's format)
//   calibration/cal_xypts.csv       its markers digitized in every camera (σ = digitizing noise)
//   calibration/images/camN.png     each camera's picture of the calibration frame
//   videos/camN.mp4                 one video per camera (grey, 8 bit)
//   points/xypts.csv                head, abdomen tip, wingtips digitized (truth + σ), DLTdv8 header
//   truth/xyzpts.csv                the true 3D points
//   truth/angles.csv                the true body pitch (θ_b, and as the digitized points give
//                                   it) and stroke-plane angle per frame
//
// Everything is deterministic for a seed. The folder is written under a temporary name and
// renamed at the end, so an interrupted run leaves no half trial.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/render/camera_rig.h"
#include "sim/render/moth_scene.h"

namespace hoverlab {

struct SyntheticTrialOptions {
  CameraRigSpec rig;
  double frame_rate_hz = 1000;
  int frames = 200;
  double sensor_noise_grey = 2.0;    // σ of the read noise, grey levels
  int blur_subframes = 1;            // > 1: average of that many renders over the exposure
  double exposure_frames = 0.5;      // shutter open for this fraction of a frame interval
  double digitizing_noise_px = 0.2;  // σ per coordinate of the digitized points
  bool matlab_digits = false;        // coefficients with 5 significant digits, as MATLAB exports
  int trail_frames = 0;              // > 0: draw each wingtip's path over that many past frames
  unsigned seed = 1;
  std::string name = "synthetic";
  void Check() const;  // throws InputError
};

struct SyntheticTrialTruth {
  std::function<MothPose(double time_s)> pose;
  nlohmann::ordered_json description;  // written to truth/truth.json (controller, scenario, ...)
};

using ProgressCallback = std::function<void(int done, int total)>;

// Throws InputError when OUT_DIR exists already (nothing is overwritten) or cannot be written.
void WriteSyntheticTrial(const MothModel& model, const SyntheticTrialTruth& truth, const SyntheticTrialOptions& options,
                         const std::string& out_dir, const ProgressCallback& progress = {});

}  // namespace hoverlab
