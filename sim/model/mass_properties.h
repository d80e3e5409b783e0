// Mass properties of the moth model, as the reduced flight model of MODEL.md needs them:
//
// - body B: mass m_b, centre of mass d_b from the hinge in the body frame (x_b, z_b), pitch
//   inertia I_b about its own centre of mass. The body is the envelope of the model's ellipsoid
//   segments (body_shape.h) at one uniform density ρ_b = m_b / V;
// - wing pair W, averaged over the wingbeat: mass m_w, cycle-mean centre of mass d_w from the
//   hinge in the stroke-plane frame (x_s, z_s), pitch inertia I_w about d_w, averaged over the
//   cycle. Each wing is a thin plate of uniform areal density σ = m_wing / (L c̄) over the
//   planform, flapping by the model's kinematics; the integrals are taken numerically. A model
//   that gives I_w (wing.pair_pitch_inertia_kg_m2) has that instead, and the pair's tensor below
//   scaled to it.
//
// For the 6DoF moth (sim/flight/six_dof_dynamics.h) the same integrals give the full inertia
// tensors, I = ∫ (|r|² 1 − r rᵀ) dm about each centre of mass: the body's in the body frame, the
// wing pair's (each wing with its root at (0, ±y_r, 0), cycle-averaged like I_w) in the
// stroke-plane frame. Both are mirror-symmetric in y, so I_xy = I_yz = 0; their (y, y) entries are
// I_b and I_w.
#pragma once

#include <Eigen/Core>

#include "sim/model/moth_model.h"

namespace hoverlab {

struct MassProperties {
  double body_mass_kg = 0;
  Eigen::Vector2d body_com_in_body_m = Eigen::Vector2d::Zero();  // d_b
  double body_pitch_inertia_kg_m2 = 0;                            // I_b
  double body_density_kg_m3 = 0;
  double wing_pair_mass_kg = 0;
  Eigen::Vector2d wing_pair_com_in_stroke_plane_m = Eigen::Vector2d::Zero();  // d_w
  double wing_pair_pitch_inertia_kg_m2 = 0;                                    // I_w
  Eigen::Matrix3d body_inertia_in_body_kg_m2 = Eigen::Matrix3d::Zero();        // about d_b; (y, y) = I_b
  Eigen::Matrix3d wing_pair_inertia_in_stroke_plane_kg_m2 = Eigen::Matrix3d::Zero();  // about d_w; (y, y) = I_w
  double wing_area_m2 = 0;          // one wing
  double wing_areal_density_kg_m2 = 0;
  double r2_over_R = 0;             // second-moment radius of the planform, r̂₂ = √(∫c r² dr / (S R²))
  // The whole moth at the hover posture, about its centre of mass, and the wings' share of it.
  double total_pitch_inertia_kg_m2 = 0;
  double wing_share_of_pitch_inertia = 0;
};

MassProperties ComputeMassProperties(const MothModel& model);

// The left wing's frame at time t in the stroke-plane frame (DESIGN of moth_model.h): span axis
// e_r, direction of increasing φ e_t, and the chord towards the leading edge. The right wing is
// the mirror image (y_s → −y_s).
struct WingAxes {
  Eigen::Vector3d span, tangent, normal, chord;
};
WingAxes LeftWingAxes(double positional_rad, double elevation_rad, double feathering_rad);

}  // namespace hoverlab
