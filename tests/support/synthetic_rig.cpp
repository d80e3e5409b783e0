#include "tests/support/synthetic_rig.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace hoverlab::testing {

PinholeCamera LookAt(const Eigen::Vector3d& center, const Eigen::Vector3d& target, double f_px,
                     const Eigen::Vector2d& principal_point_px) {
  return AimPinhole(center, target, Eigen::Vector3d::UnitZ(), f_px, principal_point_px);
}

SyntheticRig MakeRig(int num_cameras, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  SyntheticRig rig;
  for (int c = 0; c < num_cameras; ++c) {
    const double azimuth = 2 * std::numbers::pi * (c + 0.3 * jitter(rng)) / num_cameras;
    const double elevation = (c % 2 == 0 ? 0.35 : -0.25) + 0.1 * jitter(rng);
    const double distance = 0.6 + 0.1 * jitter(rng);
    const Eigen::Vector3d center = distance * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                                              std::cos(elevation) * std::sin(azimuth),
                                                              std::sin(elevation));
    const Eigen::Vector3d target(0.01 * jitter(rng), 0.01 * jitter(rng), 0.01 * jitter(rng));
    PinholeCamera pinhole = LookAt(center, target, 1200 + 100 * jitter(rng),
                                   Eigen::Vector2d(512.5 + 10 * jitter(rng), 512.5 + 10 * jitter(rng)));
    rig.pinholes.push_back(pinhole);
    rig.cameras.push_back(DltFromPinhole(pinhole));
  }
  return rig;
}

std::vector<Eigen::Vector3d> MakeCalibrationObject() {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      for (int k = 0; k < 3; ++k) points.emplace_back(0.04 * (i - 1.5), 0.04 * (j - 1.5), 0.04 * (k - 1.0));
    }
  }
  return points;
}

std::vector<Eigen::Vector3d> RandomPoints(int count, double half_width_m, std::mt19937& rng) {
  std::uniform_real_distribution<double> coordinate(-half_width_m, half_width_m);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) points.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
  return points;
}

Eigen::Vector2d AddNoise(const Eigen::Vector2d& uv, double sigma_px, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, sigma_px);
  const double du = noise(rng);
  const double dv = noise(rng);
  return uv + Eigen::Vector2d(du, dv);
}

}  // namespace hoverlab::testing
