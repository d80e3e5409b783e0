// The moth's pose at any time from a reduced-model run's samples (for rendering a simulation:
// `hoverlab synth` and `hoverlab replay`).
#pragma once

#include <algorithm>
#include <vector>

#include "sim/flight/flight_run.h"
#include "sim/render/moth_scene.h"

namespace hoverlab::app {

// Linear interpolation of the simulation's samples at TIME_S (clamped to the run; two samples at
// least).
inline MothPose PoseAt(const std::vector<FlightSample>& samples, double time_s) {
  auto later = std::lower_bound(samples.begin(), samples.end(), time_s,
                                [](const FlightSample& s, double t) { return s.time_s < t; });
  if (later == samples.begin()) later = samples.begin() + 1;
  if (later == samples.end()) later = samples.end() - 1;
  const FlightSample& a = *(later - 1);
  const FlightSample& b = *later;
  const double w = std::clamp((time_s - a.time_s) / (b.time_s - a.time_s), 0.0, 1.0);
  auto mix = [w](double x, double y) { return (1 - w) * x + w * y; };
  MothPose pose;
  pose.hinge_in_lab = Eigen::Vector3d(mix(a.hinge_x_m, b.hinge_x_m), 0.0, mix(a.hinge_z_m, b.hinge_z_m));
  pose.body_pitch_rad = mix(a.body_pitch_rad, b.body_pitch_rad);
  pose.stroke_plane_rad = mix(a.stroke_plane_rad, b.stroke_plane_rad);
  pose.time_s = time_s;
  return pose;
}

}  // namespace hoverlab::app
