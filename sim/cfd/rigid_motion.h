// The motion of a rigid part at one instant: its pose lab_from_part (x_lab = R x_part + o) and the
// first two time derivatives, from which every material point's velocity and acceleration follow,
//   v(x) = v_o + ω × r,   a(x) = a_o + α × r + ω × (ω × r),   r = x − o.
// Parts carried by other parts (a wing on the stroke-plane frame on the body) compose: for the
// child's motion relative to its parent (R_c, o_c, v_c, ω_c, ... in the parent's frame)
//   R = R_p R_c,  o = o_p + R_p o_c,  ω = ω_p + R_p ω_c,  α = α_p + R_p α_c + ω_p × (R_p ω_c),
//   v_o = v_p(o) + R_p v_c,   a_o = a_p(o) + 2 ω_p × (R_p v_c) + R_p a_c.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>

namespace hoverlab::cfd {

struct RigidMotion {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // lab_from_part
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();      // the part frame's origin, lab
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();  // of the origin
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_m_s2 = Eigen::Vector3d::Zero();  // of the origin
  Eigen::Vector3d angular_acceleration_rad_s2 = Eigen::Vector3d::Zero();

  Eigen::Vector3d ToLab(const Eigen::Vector3d& x_in_part) const { return rotation * x_in_part + origin_m; }
  Eigen::Vector3d ToPart(const Eigen::Vector3d& x_in_lab) const { return rotation.transpose() * (x_in_lab - origin_m); }
  Eigen::Vector3d PointVelocity(const Eigen::Vector3d& x_in_lab) const {
    return velocity_m_s + angular_velocity_rad_s.cross(x_in_lab - origin_m);
  }
  Eigen::Vector3d PointAcceleration(const Eigen::Vector3d& x_in_lab) const {
    const Eigen::Vector3d r = x_in_lab - origin_m;
    return acceleration_m_s2 + angular_acceleration_rad_s2.cross(r) +
           angular_velocity_rad_s.cross(angular_velocity_rad_s.cross(r));
  }
};

// PARENT's motion (lab) composed with CHILD's motion relative to the parent (see above).
RigidMotion Compose(const RigidMotion& parent, const RigidMotion& child_in_parent);

// The rotation that pitches by THETA (nose-up positive, x towards z; DESIGN.md §3) about y.
Eigen::Matrix3d PitchRotation(double theta_rad);

// A rigid motion with the derivatives of a pose history taken by central differences with step
// H_S (rotation rates from Ṙ Rᵀ, accelerations from the second difference); the pose error is
// O(h²) relative, ≈ 1e-9 for h = 1e-5 T on a smooth periodic motion of period T.
using PoseFunction3d = std::function<RigidMotion(double time_s)>;  // only rotation and origin are read
RigidMotion DifferentiatePose(const PoseFunction3d& pose, double time_s, double h_s);

}  // namespace hoverlab::cfd
