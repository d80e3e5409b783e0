// The moth of MODEL.md free in six degrees of freedom: the body B, a rigid body free in space,
// and the cycle-averaged wing pair W (the stroke-plane frame), joined to it by the wing hinge H,
// a revolute joint about the body's lateral axis y_b. MODEL.md's longitudinal model is the motion
// of this system in its plane of symmetry.
//
// Coordinates: hinge position r_h (lab), body attitude as a unit quaternion (lab_from_body = R_b),
// hinge angle φ = θ_w − θ_b (the stroke plane pitched by φ relative to the body: body_from_stroke
// = P(φ), the pitch rotation of rigid_motion.h, a rotation by −φ about y). Generalised velocities
// ν = (v_h (lab), ω (body frame), φ̇). With d_b, d_w the centres of mass (body and stroke-plane
// frames, y = 0), r = P d_w, Ω = ω − φ̇ ŷ (the stroke frame's angular velocity, body frame):
//   v_B = v_h + R_b (ω × d_b),           ω_B = ω                      (body frame)
//   v_W = v_h + R_b (Ω × r),             ω_W = Pᵀ ω − φ̇ ŷ             (stroke-plane frame)
// Each is J_k ν (Jacobians A_k, B_k) plus, in their derivatives, the velocity-product terms
//   a_B⁰ = R_b (ω × (ω × d_b)),   a_W⁰ = R_b (ω × (Ω × r) + Ω × (−φ̇ ŷ × r)),   ω̇_W⁰ = φ̇ ŷ × Pᵀ ω.
// Kane's equations (d'Alembert projected on ν, the joint's reaction drops out):
//   M ν̇ = Q − Σ_k [m_k A_kᵀ a_k⁰ + B_kᵀ (I_k ω̇_k⁰ + ω_k × I_k ω_k)],   M = Σ_k m_k A_kᵀA_k + B_kᵀ I_k B_k,
// with I_B, I_W the inertia tensors about each centre of mass (mass_properties.h) and the
// generalised forces of gravity (A_kᵀ m_k g), of the fluid (force F at H, moments M_b, M_w about H,
// all lab: Q = (F, R_bᵀ(M_b + M_w), −ŷ·R_bᵀ M_w)) and of the hinge torque T_h (the muscles' torque
// on the wings, nose-up positive, its reaction on the body: T_h in the φ row alone).
//
// The hinge modes of MODEL.md's controllers act on pitch; the lateral degrees are passive:
//   free (neurosensory):  T_h given;
//   locked (open loop):   φ̈ = 0, T_h the φ row's reaction;
//   stroke plane held (idealised): the stroke plane's pitch in the lab θ_w = asin(ẑ·R_b P x̂) (the
//     angle of its x axis with the horizontal, DESIGN.md §3) has θ̈_w = 0, a constraint J ν̇ = b
//     enforced with T_h as its multiplier.
// The controllers read θ_w and θ̇_w (StrokePlanePitchOf); in symmetric flight θ_w = θ_b + φ.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/flight/reduced_model.h"
#include "sim/flight/two_body_dynamics.h"

namespace hoverlab::cfd {

struct SixDofMothModel {
  ReducedModel planar;  // masses, centres of mass, posture, trim hinge torque (MakeCfdFlightModel)
  Eigen::Matrix3d body_inertia_in_body_kg_m2 = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d wing_inertia_in_stroke_plane_kg_m2 = Eigen::Matrix3d::Identity();
};
SixDofMothModel MakeSixDofMothModel(const ReducedModel& planar, const MassProperties& mass);

// y = (r_h, q = (w, x, y, z), φ, v_h, ω, φ̇).
enum SixDofIndex : int {
  kSixHinge = 0,
  kSixAttitude = 3,
  kSixHingeAngle = 7,
  kSixHingeVelocity = 8,
  kSixAngularVelocity = 11,
  kSixHingeAngleRate = 14
};
using SixDofState = Eigen::Matrix<double, 15, 1>;

// Fluid loads on the two parts, lab frame, moments about the hinge.
struct SixDofLoads {
  Eigen::Vector3d force_in_lab_N = Eigen::Vector3d::Zero();  // body + wings
  Eigen::Vector3d body_moment_in_lab_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d wing_moment_in_lab_Nm = Eigen::Vector3d::Zero();
};

struct SixDofDynamics {
  SixDofState derivative = SixDofState::Zero();
  double hinge_torque_Nm = 0;  // T_h (given or the constraint's reaction)
};

SixDofDynamics EvaluateSixDofDynamics(const SixDofMothModel& model, const SixDofState& y, HingeMode mode,
                                      double hinge_torque_Nm, const SixDofLoads& loads);

// Kinetic plus potential energy (gravity along −z); conserved when loads and T_h vanish.
double SixDofEnergy(const SixDofMothModel& model, const SixDofState& y);

// The symmetric state with the longitudinal coordinates of MODEL.md (hinge y = 0).
SixDofState SixDofStateFromPlanar(const FlightState<double>& planar);

// q̇ = ½ q ⊗ (0, ω) for q = (w, x, y, z) and ω in the rotated (body) frame.
Eigen::Vector4d QuaternionRate(const Eigen::Vector4d& q_wxyz, const Eigen::Vector3d& omega_in_body_rad_s);
Eigen::Quaterniond AttitudeOf(const SixDofState& y);  // normalised
Eigen::Matrix3d LabFromStrokePlane(const SixDofState& y);

struct StrokePlanePitch {
  double angle_rad = 0, rate_rad_s = 0;  // θ_w, θ̇_w
};
StrokePlanePitch StrokePlanePitchOf(const SixDofState& y);

// Yaw ψ (about z, nose to the left positive), pitch θ (nose-up, DESIGN.md §3), roll φ (about the
// body's x axis, right wing down positive): lab_from_body = R_z(ψ) P(θ) R_x(φ).
struct BodyAttitude {
  double roll_rad = 0, pitch_rad = 0, yaw_rad = 0;
};
BodyAttitude BodyAttitudeOf(const Eigen::Matrix3d& lab_from_body);

}  // namespace hoverlab::cfd
