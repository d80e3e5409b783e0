#include "sim/cfd/rigid_motion.h"

#include <cmath>

namespace hoverlab::cfd {
namespace {

// ω from Ṙ Rᵀ = [ω]×, antisymmetrised (the difference quotient is antisymmetric only to O(h²)).
Eigen::Vector3d Vee(const Eigen::Matrix3d& w) {
  return 0.5 * Eigen::Vector3d(w(2, 1) - w(1, 2), w(0, 2) - w(2, 0), w(1, 0) - w(0, 1));
}

}  // namespace

RigidMotion Compose(const RigidMotion& p, const RigidMotion& c) {
  RigidMotion out;
  out.rotation = p.rotation * c.rotation;
  out.origin_m = p.ToLab(c.origin_m);
  const Eigen::Vector3d w_c = p.rotation * c.angular_velocity_rad_s;
  const Eigen::Vector3d v_c = p.rotation * c.velocity_m_s;
  out.angular_velocity_rad_s = p.angular_velocity_rad_s + w_c;
  out.angular_acceleration_rad_s2 =
      p.angular_acceleration_rad_s2 + p.rotation * c.angular_acceleration_rad_s2 + p.angular_velocity_rad_s.cross(w_c);
  out.velocity_m_s = p.PointVelocity(out.origin_m) + v_c;
  out.acceleration_m_s2 =
      p.PointAcceleration(out.origin_m) + 2 * p.angular_velocity_rad_s.cross(v_c) + p.rotation * c.acceleration_m_s2;
  return out;
}

Eigen::Matrix3d PitchRotation(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix3d r;
  r << c, 0, -s,  //
      0, 1, 0,    //
      s, 0, c;
  return r;
}

RigidMotion DifferentiatePose(const PoseFunction3d& pose, double t, double h) {
  const RigidMotion m2 = pose(t - 2 * h), m1 = pose(t - h), p0 = pose(t), p1 = pose(t + h), p2 = pose(t + 2 * h);
  auto omega = [&](const RigidMotion& before, const RigidMotion& at, const RigidMotion& after) {
    return Vee((after.rotation - before.rotation) / (2 * h) * at.rotation.transpose());
  };
  RigidMotion out = p0;
  out.velocity_m_s = (p1.origin_m - m1.origin_m) / (2 * h);
  out.acceleration_m_s2 = (p1.origin_m - 2 * p0.origin_m + m1.origin_m) / (h * h);
  out.angular_velocity_rad_s = omega(m1, p0, p1);
  out.angular_acceleration_rad_s2 = (omega(p0, p1, p2) - omega(m2, m1, p0)) / (2 * h);
  return out;
}

}  // namespace hoverlab::cfd
