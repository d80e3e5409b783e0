// Synthetic tracks of the study's four points from known motion, for kinematics tests: a body
// pitching slowly about 34°, wings flapping at 25 Hz through ±55° with a figure-of-eight
// elevation, in a stroke plane whose angle drifts linearly. Everything in the lab frame (X
// forward, Y left, Z up) unless transformed afterwards.
#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

namespace hoverlab::testing {

struct SyntheticMothOptions {
  double frame_rate_hz = 1000;
  int frames = 400;  // 10 wingbeats at 25 Hz
  double wingbeat_hz = 25;
  double phase_rad = 0.37;  // so that reversals fall between frames
  double body_pitch_deg = 34, body_pitch_amplitude_deg = 4, body_pitch_period_s = 0.8;
  double stroke_plane_deg = 18, stroke_plane_drift_deg_per_s = 12;
  double stroke_amplitude_deg = 55, elevation_amplitude_deg = 6;
  double wing_length_m = 0.044;
};

struct SyntheticMoth {
  std::vector<Eigen::Vector3d> head, abdomen, wingtip_left, wingtip_right;
  std::vector<double> reversal_times_s;      // true stroke reversals (both wings)
  std::vector<double> half_stroke_plane_rad;  // β of the half-stroke between reversals i and i+1, by definition
  std::vector<double> body_pitch_rad;        // per frame
  std::vector<double> positional_rad, elevation_rad;  // true wing angles per frame (both wings)
  SyntheticMothOptions options;
  double StrokePlaneRad(double time_s) const;
};

SyntheticMoth MakeSyntheticMoth(const SyntheticMothOptions& options = {});

// Adds N(0, σ²) per coordinate to every finite point.
void AddNoise(std::vector<Eigen::Vector3d>* track, double sigma_m, std::mt19937& rng);

}  // namespace hoverlab::testing
