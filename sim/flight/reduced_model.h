// The constant description of the reduced longitudinal model of MODEL.md: body B and the
// cycle-averaged wing pair W, joined at the wing hinge H, with linearised cycle-averaged
// aerodynamics at the hinge and the trim values that make the hover posture an equilibrium.
//
// Trim (MODEL.md, "Trim"): at rest with θ_b = θ_b0 and θ_w = θ_w0 the lab force is F* = (0, m g),
// so F_s* = R(θ_w0)ᵀ (0, m g); the θ_b row gives the hinge torque T_wb* = −m_b g e_b,z and the θ_w
// row the aerodynamic moment M* = m_w g e_w,z − T_wb*, with e = ∂(R(θ) d)/∂θ at the posture. The
// derivatives D_F, D_M come from the derivatives file; its own trim values (F_s, M of the
// quasi-steady trim) are kept for comparison only.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "sim/flight/aero_derivatives.h"
#include "sim/model/mass_properties.h"
#include "sim/model/moth_model.h"

namespace hoverlab {

struct ReducedModel {
  double gravity_m_s2 = 9.81;
  double period_s = 0.04;                                        // T
  double wing_length_m = 0.0;                                    // L, for the controller normalisation (DESIGN.md §3)
  double body_mass_kg = 0.0;                                     // m_b
  double wing_mass_kg = 0.0;                                     // m_w (the pair)
  Eigen::Vector2d body_com_in_body_m = Eigen::Vector2d::Zero();  // d_b (x_b, z_b)
  Eigen::Vector2d wing_com_in_stroke_plane_m = Eigen::Vector2d::Zero();  // d_w (x_s, z_s)
  double body_inertia_kg_m2 = 0.0;                                       // I_b about the body's centre of mass
  double wing_inertia_kg_m2 = 0.0;                                       // I_w about the wing pair's centre of mass
  double body_pitch0_rad = 0.0;                                          // θ_b0
  double stroke_plane0_rad = 0.0;                                        // θ_w0
  // Trim values (see above), and the linearised aerodynamics about them (aero_derivatives.h).
  Eigen::Vector2d trim_force_in_stroke_plane_N = Eigen::Vector2d::Zero();  // F_s*
  double trim_moment_Nm = 0.0;                                             // M*
  double trim_hinge_torque_Nm = 0.0;                                       // T_wb*
  Eigen::Matrix<double, 2, 3> D_F = Eigen::Matrix<double, 2, 3>::Zero();
  Eigen::Matrix<double, 1, 3> D_M = Eigen::Matrix<double, 1, 3>::Zero();
  // The optional periodic mode (MODEL.md, "Quasi-steady, time-periodic"): the instantaneous
  // blade-element loads (F_s,x, F_s,z, M_a about the hinge) at time t for hinge velocity (u, w) and
  // pitch rate q, replacing the linearised ones; double precision only. Empty: linearised.
  std::function<Eigen::Vector3d(double time_s, double u_m_s, double w_m_s, double q_rad_s)> periodic_aero;

  double total_mass_kg() const { return body_mass_kg + wing_mass_kg; }
  // m g L and m g L T: the scales of the normalised gains G_V* and G_C* (paper Eqs. 16–17).
  double angle_gain_scale() const { return total_mass_kg() * gravity_m_s2 * wing_length_m; }
  double rate_gain_scale() const { return angle_gain_scale() * period_s; }
};

// Mass properties from the moth model, D_F and D_M from the derivatives file, and the trim of
// MODEL.md (SetEquilibriumTrim).
ReducedModel MakeReducedModel(const MothModel& moth, const MassProperties& mass, const AeroDerivatives& derivatives);

// Sets F_s*, M* and T_wb* from MODEL.md's formulas for the model's masses and posture.
void SetEquilibriumTrim(ReducedModel* model);

// The hinge's lab velocity (x, z) at t = 0 (the centre of mass's, the moth being released without
// rotating) whose wingbeat mean is zero when the whole moth is accelerated by the periodic loads at
// the hover posture (u = w = q = 0):
//   v₀ = −(1/T) ∫₀ᵀ ∫₀ᵗ R(θ_w0) (F_s(t') − F̄_s) / m dt' dt,
// by the midpoint rule over PHASES samples. A moth released at rest drifts at −v₀ on average; the
// CFD's free cases are released at the same quantity measured in the CFD (data/cases). Zero for
// linearised aerodynamics (no within-wingbeat loads).
Eigen::Vector2d ZeroDriftReleaseVelocity(const ReducedModel& model, int phases = 512);

}  // namespace hoverlab
