// Quasi-steady blade-element aerodynamics of the flapping wings (MODEL.md, "Aerodynamics").
//
// Each wing is cut into spanwise strips of chord c(r). A strip's velocity through still air is
// the flapping velocity of its point on the feathering axis plus the rigid-body velocity of the
// hinge frame, v = v_flap + (u, 0, w) + q × p, with (u, w) the hinge velocity and q the pitch
// rate in the stroke-plane frame; only its part normal to the span, U = |v_⊥|, counts. With α the
// angle between the chord (towards the leading edge) and v_⊥, folded into [0°, 90°] when the
// trailing edge leads, the strip carries
//
//   translational  dF = ½ ρ U² c dr (C_L(α) l̂ + C_D(α) d̂)        Dickinson, Lehmann & Sane 1999:
//                  C_L = 0.225 + 1.58 sin(2.13α − 7.20),  C_D = 1.92 − 1.55 cos(2.04α − 9.82), α in degrees
//   rotational     dF = C_rot ρ c² dr (ω × v_⊥)                   Sane & Dickinson 2002: C_rot = π(0.75 − x̂₀),
//                  ω the plate's angular velocity about its span (|dF| = C_rot ρ ω U c² dr,
//                  perpendicular to the flow: the Kutta–Joukowski force of the rotational circulation)
//   added mass     dF = −ρ (π/4) c² dr a_n n̂                       a_n = d(v_mid · n̂)/dt at the mid-chord
//
// with d̂ opposing v_⊥, l̂ perpendicular to it on the side the chord is pitched to, n̂_l the
// plate normal on the lift side and n̂ the plate normal. Translational and rotational forces act
// on the feathering axis (x̂₀ chords behind the leading edge; the quarter chord by default), the
// added-mass force at the mid-chord. Rates and accelerations of the prescribed kinematics are
// taken by central differences in time (h = 1e-4 T; errors ~1e-7 relative). A steady pitch rate
// q enters the velocities only: the orientation is frozen over the cycle, as in the study's
// derivative procedure.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "sim/model/moth_model.h"

namespace hoverlab {

double LiftCoefficientDickinson1999(double alpha_deg);
double DragCoefficientDickinson1999(double alpha_deg);
double RotationalCoefficientSaneDickinson2002(double feathering_axis_chords);

struct WingPose {
  double positional_rad = 0, elevation_rad = 0, feathering_rad = 0;  // φ, ψ, θ_f (moth_model.h)
};
using PoseFunction = std::function<WingPose(double time_s)>;
PoseFunction ModelPose(const MothModel& model);

// The motion of the hinge frame (stroke-plane frame) through still air.
struct BodyMotion {
  double u_m_s = 0;      // hinge velocity along x_s
  double w_m_s = 0;      // hinge velocity along z_s
  double q_rad_s = 0;    // pitch rate, nose-up positive
};

struct QuasiSteadyOptions {
  int strips = 40;
  bool translational = true, rotational = true, added_mass = true;
};

// Loads of one wing or of the pair, in the stroke-plane frame, about the hinge (the origin).
struct WingLoads {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();  // r × F about the hinge; pitch nose-up = −moment.y
  Eigen::Vector3d center_of_pressure_m = Eigen::Vector3d::Zero();  // |dF|-weighted point of application
  double pitch_moment_Nm() const { return -moment_Nm.y(); }
};

// SIDE = +1 left wing, −1 right wing (its mirror image).
WingLoads WingLoadsAt(const MothModel& model, const PoseFunction& pose, double time_s, const BodyMotion& motion,
                      double side, const QuasiSteadyOptions& options = {});
// Both wings with the model's kinematics.
WingLoads PairLoadsAt(const MothModel& model, double time_s, const BodyMotion& motion,
                      const QuasiSteadyOptions& options = {});

// The cycle mean over SAMPLES uniform phases (exact for the periodic integrand up to aliasing).
WingLoads CycleMeanLoads(const MothModel& model, const BodyMotion& motion, int samples = 256,
                         const QuasiSteadyOptions& options = {});

}  // namespace hoverlab
