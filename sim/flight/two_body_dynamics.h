// The planar two-body moth of MODEL.md: hinge position r_h = (x_h, z_h), body pitch θ_b and
// stroke-plane pitch θ_w. Lagrange's equations M(q) q̈ + c(q, q̇) = Q, written with
//   R(θ) the planar rotation (x → z for positive θ), e_b = ∂(R(θ_b) d_b)/∂θ_b, e_w likewise,
//   m = m_b + m_w, J_b = I_b + m_b |d_b|², J_w = I_w + m_w |d_w|²:
//
//   m r̈_h + m_b e_b θ̈_b + m_w e_w θ̈_w = f,   f = F + (0, −m g) + m_b θ̇_b² R(θ_b) d_b + m_w θ̇_w² R(θ_w) d_w
//   m_b e_b·r̈_h + J_b θ̈_b = −m_b g e_b,z − T_h
//   m_w e_w·r̈_h + J_w θ̈_w = −m_w g e_w,z + M_a + T_h
//
// with the aerodynamics at the hinge, in the stroke-plane frame ((u, w) = R(θ_w)ᵀ ṙ_h, q = θ̇_w):
//   F = R(θ_w) (F_s* + D_F (u, w, q)) + F_pulse,   M_a = M* + D_M (u, w, q) + M_pulse.
//
// Eliminating r̈_h leaves a symmetric 2×2 system for (θ̈_b, θ̈_w):
//   A11 = J_b − m_b²|d_b|²/m,  A22 = J_w − m_w²|d_w|²/m,  A12 = −(m_b m_w/m) e_b·e_w,
//   A [θ̈_b; θ̈_w] = [r_b − T_h; r_w + T_h],  r_b = −m_b g e_b,z − (m_b/m) e_b·f,  r_w = −m_w g e_w,z + M_a − (m_w/m)
//   e_w·f.
// The hinge torque T_h is either given (free hinge: T_h = T_wb* + T_C) or the reaction that
// enforces a constraint, found by adding the two rows:
//   locked (open loop, θ̈_w = θ̈_b = α):       (A11 + 2 A12 + A22) α = r_b + r_w
//   stroke plane held (idealised, θ̈_w = 0):   (A11 + A12) θ̈_b = r_b + r_w
// Energy E = ½ m|ṙ_h|² + m_b θ̇_b ṙ_h·e_b + m_w θ̇_w ṙ_h·e_w + ½ J_b θ̇_b² + ½ J_w θ̇_w² + g (m z_h + m_b (R d_b)_z + m_w
// (R d_w)_z) is conserved when F, M_a and T_h vanish.
#pragma once

#include <Eigen/Core>
#include <type_traits>
#include <cmath>

#include "sim/flight/reduced_model.h"

namespace hoverlab {

// The state y = (q, q̇): indices into FlightState.
enum FlightStateIndex : int {
  kHingeX = 0,
  kHingeZ,
  kBodyPitch,
  kStrokePlane,
  kHingeXRate,
  kHingeZRate,
  kBodyPitchRate,
  kStrokePlaneRate
};
template <typename T>
using FlightState = Eigen::Matrix<T, 8, 1>;

enum class HingeMode {
  kFree,             // T_h given
  kLocked,           // θ_w − θ_b fixed (open loop)
  kStrokePlaneHeld,  // θ̇_w = 0 (idealised controller; the state must start with θ̇_w = 0)
};

// Loads added to the aerodynamics at the hinge: the perturbation pulse (lab frame).
template <typename T>
struct ExternalLoad {
  Eigen::Matrix<T, 2, 1> force_in_lab_N = Eigen::Matrix<T, 2, 1>::Zero();
  T moment_Nm = T(0);
};

template <typename T>
struct FlightDynamics {
  FlightState<T> derivative;  // ẏ
  T hinge_torque_Nm;          // T_h (given or the constraint's reaction)
  T aero_moment_Nm;           // M_a, pulse included
  T u_m_s, w_m_s;             // hinge velocity in the stroke-plane frame
};

template <typename T>
FlightDynamics<T> EvaluateFlightDynamics(const ReducedModel& p, const FlightState<T>& y, HingeMode mode,
                                         const T& hinge_torque_Nm, const ExternalLoad<T>& load,
                                         double time_s = 0.0) {
  using std::cos;
  using std::sin;
  const double m_b = p.body_mass_kg, m_w = p.wing_mass_kg, m = m_b + m_w, g = p.gravity_m_s2;
  const Eigen::Vector2d& d_b = p.body_com_in_body_m;
  const Eigen::Vector2d& d_w = p.wing_com_in_stroke_plane_m;
  const T cb = cos(y[kBodyPitch]), sb = sin(y[kBodyPitch]);
  const T cw = cos(y[kStrokePlane]), sw = sin(y[kStrokePlane]);
  // R(θ) d and e = (−(R d)_z, (R d)_x).
  const T rb_x = cb * d_b.x() - sb * d_b.y(), rb_z = sb * d_b.x() + cb * d_b.y();
  const T rw_x = cw * d_w.x() - sw * d_w.y(), rw_z = sw * d_w.x() + cw * d_w.y();
  const T eb_x = -rb_z, eb_z = rb_x, ew_x = -rw_z, ew_z = rw_x;
  const T& vx = y[kHingeXRate];
  const T& vz = y[kHingeZRate];
  const T& wb = y[kBodyPitchRate];
  const T& ww = y[kStrokePlaneRate];

  FlightDynamics<T> out;
  // Linearised cycle-averaged aerodynamics (paper Eq. 18) in the stroke-plane frame.
  out.u_m_s = cw * vx + sw * vz;
  out.w_m_s = -sw * vx + cw * vz;
  T fs_x =
      p.trim_force_in_stroke_plane_N.x() + p.D_F(0, 0) * out.u_m_s + p.D_F(0, 1) * out.w_m_s + p.D_F(0, 2) * ww;
  T fs_z =
      p.trim_force_in_stroke_plane_N.y() + p.D_F(1, 0) * out.u_m_s + p.D_F(1, 1) * out.w_m_s + p.D_F(1, 2) * ww;
  out.aero_moment_Nm =
      p.trim_moment_Nm + p.D_M(0, 0) * out.u_m_s + p.D_M(0, 1) * out.w_m_s + p.D_M(0, 2) * ww + load.moment_Nm;
  if constexpr (std::is_same_v<T, double>) {
    if (p.periodic_aero) {
      const Eigen::Vector3d loads = p.periodic_aero(time_s, out.u_m_s, out.w_m_s, ww);
      fs_x = loads.x();
      fs_z = loads.y();
      out.aero_moment_Nm = loads.z() + load.moment_Nm;
    }
  }
  const T f_x = cw * fs_x - sw * fs_z + load.force_in_lab_N.x() + m_b * wb * wb * rb_x + m_w * ww * ww * rw_x;
  const T f_z = sw * fs_x + cw * fs_z + load.force_in_lab_N.y() - m * g + m_b * wb * wb * rb_z + m_w * ww * ww * rw_z;

  const double J_b = p.body_inertia_kg_m2 + m_b * d_b.squaredNorm();
  const double J_w = p.wing_inertia_kg_m2 + m_w * d_w.squaredNorm();
  const double A11 = J_b - m_b * m_b * d_b.squaredNorm() / m;
  const double A22 = J_w - m_w * m_w * d_w.squaredNorm() / m;
  const T A12 = -(m_b * m_w / m) * (eb_x * ew_x + eb_z * ew_z);
  const T r_b = -m_b * g * eb_z - (m_b / m) * (eb_x * f_x + eb_z * f_z);
  const T r_w = -m_w * g * ew_z + out.aero_moment_Nm - (m_w / m) * (ew_x * f_x + ew_z * f_z);

  T alpha_b = T(0), alpha_w = T(0);
  switch (mode) {
    case HingeMode::kFree: {
      out.hinge_torque_Nm = hinge_torque_Nm;
      const T rhs_b = r_b - hinge_torque_Nm, rhs_w = r_w + hinge_torque_Nm;
      const T det = A11 * A22 - A12 * A12;
      alpha_b = (A22 * rhs_b - A12 * rhs_w) / det;
      alpha_w = (A11 * rhs_w - A12 * rhs_b) / det;
      break;
    }
    case HingeMode::kLocked:
      alpha_b = (r_b + r_w) / (A11 + 2.0 * A12 + A22);
      alpha_w = alpha_b;
      out.hinge_torque_Nm = (A12 + A22) * alpha_b - r_w;
      break;
    case HingeMode::kStrokePlaneHeld:
      alpha_b = (r_b + r_w) / (A11 + A12);
      alpha_w = T(0);
      out.hinge_torque_Nm = A12 * alpha_b - r_w;
      break;
  }
  out.derivative[kHingeX] = vx;
  out.derivative[kHingeZ] = vz;
  out.derivative[kBodyPitch] = wb;
  out.derivative[kStrokePlane] = ww;
  out.derivative[kHingeXRate] = (f_x - m_b * eb_x * alpha_b - m_w * ew_x * alpha_w) / m;
  out.derivative[kHingeZRate] = (f_z - m_b * eb_z * alpha_b - m_w * ew_z * alpha_w) / m;
  out.derivative[kBodyPitchRate] = alpha_b;
  out.derivative[kStrokePlaneRate] = alpha_w;
  return out;
}

template <typename T>
T MechanicalEnergy(const ReducedModel& p, const FlightState<T>& y) {
  using std::cos;
  using std::sin;
  const double m_b = p.body_mass_kg, m_w = p.wing_mass_kg, m = m_b + m_w;
  const Eigen::Vector2d& d_b = p.body_com_in_body_m;
  const Eigen::Vector2d& d_w = p.wing_com_in_stroke_plane_m;
  const T cb = cos(y[kBodyPitch]), sb = sin(y[kBodyPitch]);
  const T cw = cos(y[kStrokePlane]), sw = sin(y[kStrokePlane]);
  const T rb_x = cb * d_b.x() - sb * d_b.y(), rb_z = sb * d_b.x() + cb * d_b.y();
  const T rw_x = cw * d_w.x() - sw * d_w.y(), rw_z = sw * d_w.x() + cw * d_w.y();
  const T& vx = y[kHingeXRate];
  const T& vz = y[kHingeZRate];
  const T& wb = y[kBodyPitchRate];
  const T& ww = y[kStrokePlaneRate];
  const double J_b = p.body_inertia_kg_m2 + m_b * d_b.squaredNorm();
  const double J_w = p.wing_inertia_kg_m2 + m_w * d_w.squaredNorm();
  const T kinetic = 0.5 * m * (vx * vx + vz * vz) + m_b * wb * (-rb_z * vx + rb_x * vz) +
                    m_w * ww * (-rw_z * vx + rw_x * vz) + 0.5 * J_b * wb * wb + 0.5 * J_w * ww * ww;
  const T potential = p.gravity_m_s2 * (m * y[kHingeZ] + m_b * rb_z + m_w * rw_z);
  return kinetic + potential;
}

}  // namespace hoverlab
