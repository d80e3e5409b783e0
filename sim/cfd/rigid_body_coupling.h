// Explicit coupling of rigid bodies to the flow, as in the study (density ratio ≈ 800, so the
// added mass of the fluid is a small fraction of the body's and a loosely coupled scheme is
// stable): the loads that the flow exerts at tⁿ are held over [tⁿ, tⁿ⁺¹] while the body equations
// advance (classical Runge–Kutta 4), the bodies are placed at tⁿ⁺¹, and the flow takes its step.
//
// Longitudinal systems (x–z translation and pitch about y) and their 6DoF counterparts:
// - FreeBody3Dof: one rigid body (the falling or towed sphere of the validation), m ẍ = F + m g,
//   I θ̈ = M;
// - FreeBody6Dof: the same body free in space, m ẍ = F + m g and Euler's equations in the body
//   frame I ω̇ = Rᵀ M − ω × I ω (full inertia tensor I, attitude R a unit quaternion, q̇ = ½ q ⊗ ω);
//   the translation is FreeBody3Dof's exact parabola, the rotation classical Runge–Kutta 4 under
//   the held lab moment, the quaternion renormalised after each step;
// - CoupledMothFlight: the two-body moth of MODEL.md (two_body_dynamics.h, the same equations as
//   the reduced model) with the CFD loads in place of the linearised aerodynamics, and the hinge
//   torque from the same controllers (controller.h: open loop, idealised, neurosensory with the
//   delay buffer of delay_buffer.h, read at the Runge–Kutta stages exactly as closed_loop.h does).
//   The loads: F the total fluid force on body and wings (lab), M_w the pitch moment of the wings'
//   loads about the hinge (the θ_w row of MODEL.md), M_b that of the body's loads (the θ_b row).
//   two_body_dynamics.h takes one aerodynamic moment, in the θ_w row; M_b enters the θ_b row
//   exactly by passing M_a = M_w + M_b and the hinge torque T_h − M_b (the two rows then read
//   r_b − T_h + M_b and r_w + M_w + T_h), so the true hinge torque is the reported one + M_b.
//   The wings enter the mass matrix as the cycle-averaged pair of MODEL.md (mass properties of
//   sim/model); the inertial loads of their flapping (≈ 4 % of the mass) are not fed back.
// - CoupledMothFlight6Dof: the same moth free in 6DoF (six_dof_dynamics.h), the stroke plane
//   joined to the body by the hinge about its lateral axis, the same hinge torque and controllers
//   acting on the stroke plane's pitch in the lab; it takes the fluid moments as 3-vectors, so M_b
//   needs no trick and its hinge torque is the true one. In symmetric flight it is
//   CoupledMothFlight (tests/cfd/rigid_body_coupling_test.cpp, six_dof_dynamics_test.cpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "sim/cfd/rigid_motion.h"
#include "sim/cfd/six_dof_dynamics.h"
#include "sim/flight/controller.h"
#include "sim/flight/delay_buffer.h"
#include "sim/flight/reduced_model.h"
#include "sim/flight/two_body_dynamics.h"

namespace hoverlab::cfd {

struct FreeBody3Dof {
  double mass_kg = 1, pitch_inertia_kg_m2 = 1;
  Eigen::Vector2d gravity_m_s2 = Eigen::Vector2d::Zero();  // (x, z)
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero(), velocity_m_s = Eigen::Vector2d::Zero();
  double pitch_rad = 0, pitch_rate_rad_s = 0;
  // The accelerations of the last Step (for the wall acceleration of the next placement).
  Eigen::Vector2d acceleration_m_s2 = Eigen::Vector2d::Zero();
  double pitch_acceleration_rad_s2 = 0;
  // Advances by DT under the held fluid force (x, z) and pitch moment (nose-up positive); with
  // constant loads the motion is a parabola, which this integrates exactly.
  void Step(const Eigen::Vector2d& force_N, double moment_Nm, double dt_s);
};

struct FreeBody6Dof {
  double mass_kg = 1;
  Eigen::Matrix3d inertia_in_body_kg_m2 = Eigen::Matrix3d::Identity();  // about the centre of mass
  Eigen::Vector3d gravity_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero(), velocity_m_s = Eigen::Vector3d::Zero();  // centre of mass
  Eigen::Quaterniond lab_from_body = Eigen::Quaterniond::Identity();
  Eigen::Vector3d angular_velocity_in_body_rad_s = Eigen::Vector3d::Zero();
  // The accelerations at the end of the last Step under its loads (for the next placement).
  Eigen::Vector3d acceleration_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_acceleration_in_body_rad_s2 = Eigen::Vector3d::Zero();
  // Advances by DT under the held fluid force and moment about the centre of mass (lab).
  void Step(const Eigen::Vector3d& force_in_lab_N, const Eigen::Vector3d& moment_in_lab_Nm, double dt_s);
  // lab_from_body with its rates, for the placement (moving_body.h).
  RigidMotion Motion() const;
  Eigen::Vector3d AngularMomentumInLab() const;  // about the centre of mass
  double RotationalEnergy() const;
};

struct HingeLoads {
  Eigen::Vector2d force_in_lab_N = Eigen::Vector2d::Zero();  // (x, z), body + wings
  double wing_moment_Nm = 0;                                 // about the hinge, nose-up positive
  double body_moment_Nm = 0;
};

// The reduced model of MODEL.md with the masses and posture of the moth and no aerodynamics of
// its own (zero trim force, trim moment and derivatives: the CFD supplies them); the trim hinge
// torque T_wb* = −m_b g e_b,z is kept, so the controllers' T_C means what it means there.
ReducedModel MakeCfdFlightModel(const MothModel& moth, const MassProperties& mass);

class CoupledMothFlight {
 public:
  // The hover posture, tilted by INITIAL_TILT (body and stroke plane together; with the
  // idealised controller only the body), hinge at HINGE (x, z) moving at HINGE_VELOCITY (lab x, z;
  // no rotation).
  CoupledMothFlight(const ReducedModel& model, const ControllerSettings& controller, double initial_tilt_rad,
                    const Eigen::Vector2d& hinge_m, double dt_s,
                    const Eigen::Vector2d& hinge_velocity_m_s = Eigen::Vector2d::Zero());

  void Step(const HingeLoads& loads);
  const FlightState<double>& state() const { return state_; }
  double time_s() const { return static_cast<double>(steps_) * dt_s_; }
  // Everything a restart needs (checkpoint.h): the state vector, the step count and the delay
  // history, as doubles. Restore takes what Record gave at the same settings; it throws
  // std::invalid_argument when the record's layout does not fit.
  std::vector<double> Record() const;
  void Restore(const std::vector<double>& record);

  // The dynamics at the current state under LOADS: accelerations, and the hinge torque
  // (true_hinge_torque adds M_b back, see above).
  FlightDynamics<double> Evaluate(const HingeLoads& loads) const { return Evaluate(state_, loads, 0.0); }
  double TrueHingeTorque(const FlightDynamics<double>& dynamics, const HingeLoads& loads) const {
    return dynamics.hinge_torque_Nm + loads.body_moment_Nm;
  }
  // T_C = T_h − T_wb*.
  double ControlTorque(const FlightDynamics<double>& dynamics, const HingeLoads& loads) const {
    return TrueHingeTorque(dynamics, loads) - model_.trim_hinge_torque_Nm;
  }

 private:
  FlightDynamics<double> Evaluate(const FlightState<double>& y, const HingeLoads& loads, double ahead_s) const;
  ReducedModel model_;
  ControllerType type_;
  HingeMode mode_;
  NeurosensoryGains<double> gains_;
  double dt_s_;
  DelayBuffer<double> history_;
  FlightState<double> state_;
  long steps_ = 0;
};

class CoupledMothFlight6Dof {
 public:
  // The initial state of CoupledMothFlight (the tilted hover posture, the hinge moving at
  // HINGE_VELOCITY in the x–z plane), hinge at HINGE.
  CoupledMothFlight6Dof(const SixDofMothModel& model, const ControllerSettings& controller, double initial_tilt_rad,
                        const Eigen::Vector3d& hinge_m, double dt_s,
                        const Eigen::Vector2d& hinge_velocity_m_s = Eigen::Vector2d::Zero());

  void Step(const SixDofLoads& loads);
  const SixDofState& state() const { return state_; }
  const SixDofMothModel& model() const { return model_; }
  double time_s() const { return static_cast<double>(steps_) * dt_s_; }
  // Everything a restart needs (checkpoint.h): the state vector, the step count and the delay
  // history, as doubles. Restore takes what Record gave at the same settings; it throws
  // std::invalid_argument when the record's layout does not fit.
  std::vector<double> Record() const;
  void Restore(const std::vector<double>& record);

  SixDofDynamics Evaluate(const SixDofLoads& loads) const { return Evaluate(state_, loads, 0.0); }
  // T_C = T_h − T_wb*.
  double ControlTorque(const SixDofDynamics& dynamics) const {
    return dynamics.hinge_torque_Nm - model_.planar.trim_hinge_torque_Nm;
  }

 private:
  SixDofDynamics Evaluate(const SixDofState& y, const SixDofLoads& loads, double ahead_s) const;
  SixDofMothModel model_;
  ControllerType type_;
  HingeMode mode_;
  NeurosensoryGains<double> gains_;
  double dt_s_;
  DelayBuffer<double> history_;
  SixDofState state_;
  long steps_ = 0;
};

}  // namespace hoverlab::cfd
