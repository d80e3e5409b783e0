#include "tests/support/synthetic_moth.h"

#include <cmath>
#include <numbers>

namespace hoverlab::testing {
namespace {

constexpr double kPi = std::numbers::pi;
double Rad(double deg) { return deg * kPi / 180; }

struct Pose {
  Eigen::Vector3d head, abdomen, tip_left, tip_right;
  double pitch, positional, elevation;
};

Pose PoseAt(const SyntheticMothOptions& o, double t) {
  Pose pose;
  pose.pitch = Rad(o.body_pitch_deg) + Rad(o.body_pitch_amplitude_deg) * std::sin(2 * kPi * t / o.body_pitch_period_s);
  const Eigen::Vector3d body(0.001 * std::sin(2 * kPi * 0.7 * t), 0.0, 0.0005 * t);  // slow drift
  const Eigen::Vector3d axis(std::cos(pose.pitch), 0, std::sin(pose.pitch));
  const Eigen::Vector3d dorsal(-std::sin(pose.pitch), 0, std::cos(pose.pitch));
  pose.head = body + 0.012 * axis;
  pose.abdomen = body - 0.030 * axis;
  const double beta = Rad(o.stroke_plane_deg + o.stroke_plane_drift_deg_per_s * t);
  const double wt = 2 * kPi * o.wingbeat_hz * t + o.phase_rad;
  pose.positional = Rad(o.stroke_amplitude_deg) * std::cos(wt);
  pose.elevation = Rad(o.elevation_amplitude_deg) * std::sin(2 * wt);
  const Eigen::Vector3d d(std::cos(beta), 0, std::sin(beta)), n(-std::sin(beta), 0, std::cos(beta));
  auto tip = [&](double side) {
    const Eigen::Vector3d hinge = body + 0.002 * dorsal + side * 0.003 * Eigen::Vector3d::UnitY();
    const double phi = pose.positional, psi = pose.elevation;
    return Eigen::Vector3d(hinge + o.wing_length_m * (std::sin(phi) * std::cos(psi) * d +
                                                      side * std::cos(phi) * std::cos(psi) * Eigen::Vector3d::UnitY() +
                                                      std::sin(psi) * n));
  };
  pose.tip_left = tip(+1);
  pose.tip_right = tip(-1);
  return pose;
}

}  // namespace

double SyntheticMoth::StrokePlaneRad(double time_s) const {
  return Rad(options.stroke_plane_deg + options.stroke_plane_drift_deg_per_s * time_s);
}

SyntheticMoth MakeSyntheticMoth(const SyntheticMothOptions& o) {
  SyntheticMoth moth;
  moth.options = o;
  for (int k = 0; k < o.frames; ++k) {
    const Pose pose = PoseAt(o, k / o.frame_rate_hz);
    moth.head.push_back(pose.head);
    moth.abdomen.push_back(pose.abdomen);
    moth.wingtip_left.push_back(pose.tip_left);
    moth.wingtip_right.push_back(pose.tip_right);
    moth.body_pitch_rad.push_back(pose.pitch);
    moth.positional_rad.push_back(pose.positional);
    moth.elevation_rad.push_back(pose.elevation);
  }
  // Reversals where 2π f t + phase = kπ.
  const double duration = (o.frames - 1) / o.frame_rate_hz;
  for (int k = 0;; ++k) {
    const double t = (k * kPi - o.phase_rad) / (2 * kPi * o.wingbeat_hz);
    if (t > duration) break;
    if (t >= 0) moth.reversal_times_s.push_back(t);
  }
  for (std::size_t i = 0; i + 1 < moth.reversal_times_s.size(); ++i) {
    const Pose a = PoseAt(o, moth.reversal_times_s[i]), b = PoseAt(o, moth.reversal_times_s[i + 1]);
    Eigen::Vector3d v = b.tip_left - a.tip_left;
    if (v.x() < 0) v = -v;
    moth.half_stroke_plane_rad.push_back(std::asin(v.z() / v.norm()));
  }
  return moth;
}

void AddNoise(std::vector<Eigen::Vector3d>* track, double sigma_m, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, sigma_m);
  for (auto& x : *track) {
    const double dx = noise(rng), dy = noise(rng), dz = noise(rng);
    x += Eigen::Vector3d(dx, dy, dz);
  }
}

}  // namespace hoverlab::testing
