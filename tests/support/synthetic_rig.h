// Synthetic camera rigs with known truth, for round-trip tests, the benchmark and the shipped
// example: cameras on a sphere around the lab origin looking at it, like a hover arena.
#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "calib/dlt.h"
#include "calib/pinhole.h"

namespace hoverlab::testing {

struct SyntheticRig {
  std::vector<PinholeCamera> pinholes;
  std::vector<DltCamera> cameras;
  int width_px = 1024, height_px = 1024;
};

// A camera at CENTER looking at TARGET with lab +Z up in the image (v grows downwards).
PinholeCamera LookAt(const Eigen::Vector3d& center, const Eigen::Vector3d& target, double f_px,
                     const Eigen::Vector2d& principal_point_px);

// NUM_CAMERAS cameras 0.5–0.7 m from the origin, spread in azimuth and elevation, f ≈ 1200 px.
SyntheticRig MakeRig(int num_cameras, unsigned seed);

// A calibration frame: a 4 × 4 × 3 grid of points 40 mm apart centred on the origin (48 points).
std::vector<Eigen::Vector3d> MakeCalibrationObject();

// Uniform random points in a cube of half-width HALF_WIDTH_M about the origin.
std::vector<Eigen::Vector3d> RandomPoints(int count, double half_width_m, std::mt19937& rng);

// (u, v) + N(0, σ²) per coordinate.
Eigen::Vector2d AddNoise(const Eigen::Vector2d& uv, double sigma_px, std::mt19937& rng);

}  // namespace hoverlab::testing
