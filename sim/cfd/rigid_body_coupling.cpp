#include "sim/cfd/rigid_body_coupling.h"

#include "sim/flight/closed_loop.h"

namespace hoverlab::cfd {

void FreeBody3Dof::Step(const Eigen::Vector2d& force_N, double moment_Nm, double dt) {
  acceleration_m_s2 = force_N / mass_kg + gravity_m_s2;
  pitch_acceleration_rad_s2 = moment_Nm / pitch_inertia_kg_m2;
  position_m += dt * velocity_m_s + 0.5 * dt * dt * acceleration_m_s2;
  velocity_m_s += dt * acceleration_m_s2;
  pitch_rad += dt * pitch_rate_rad_s + 0.5 * dt * dt * pitch_acceleration_rad_s2;
  pitch_rate_rad_s += dt * pitch_acceleration_rad_s2;
}

ReducedModel MakeCfdFlightModel(const MothModel& moth, const MassProperties& mass) {
  ReducedModel model = MakeReducedModel(moth, mass, AeroDerivatives{});
  model.trim_force_in_stroke_plane_N.setZero();
  model.trim_moment_Nm = 0;
  model.D_F.setZero();
  model.D_M.setZero();
  return model;
}

CoupledMothFlight::CoupledMothFlight(const ReducedModel& model, const ControllerSettings& controller,
                                     double initial_tilt_rad, const Eigen::Vector2d& hinge_m, double dt_s)
    : model_(model),
      type_(controller.type),
      mode_(HingeModeOf(controller.type)),
      gains_(GainsInSi(controller, model)),
      dt_s_(dt_s),
      history_(dt_s) {
  Perturbation<double> tilt;
  tilt.initial_tilt_rad = initial_tilt_rad;
  state_ = ClosedLoopFlight<double>::InitialState(model_, type_, tilt);
  state_[kHingeX] = hinge_m.x();
  state_[kHingeZ] = hinge_m.y();
  history_.Push(state_[kStrokePlane], state_[kStrokePlaneRate]);
}

FlightDynamics<double> CoupledMothFlight::Evaluate(const FlightState<double>& y, const HingeLoads& loads,
                                                   double ahead_s) const {
  double hinge_torque = 0;
  if (type_ == ControllerType::kNeurosensory) {
    const double angle = y[kStrokePlane], rate = y[kStrokePlaneRate];
    const double delayed_rate = history_.Lookup(gains_.t_C_s, ahead_s, angle, rate).rate;
    const double delayed_angle = history_.Lookup(gains_.t_V_s, ahead_s, angle, rate).value;
    hinge_torque =
        model_.trim_hinge_torque_Nm + NeurosensoryTorque(gains_, delayed_rate, delayed_angle, model_.stroke_plane0_rad);
  }
  ExternalLoad<double> load;
  load.force_in_lab_N = loads.force_in_lab_N;
  load.moment_Nm = loads.wing_moment_Nm + loads.body_moment_Nm;
  return EvaluateFlightDynamics(model_, y, mode_, hinge_torque - loads.body_moment_Nm, load);
}

void CoupledMothFlight::Step(const HingeLoads& loads) {
  const double h = dt_s_;
  const FlightState<double> k1 = Evaluate(state_, loads, 0.0).derivative;
  const FlightState<double> k2 = Evaluate(state_ + (0.5 * h) * k1, loads, 0.5 * h).derivative;
  const FlightState<double> k3 = Evaluate(state_ + (0.5 * h) * k2, loads, 0.5 * h).derivative;
  const FlightState<double> k4 = Evaluate(state_ + h * k3, loads, h).derivative;
  state_ += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  ++steps_;
  history_.Push(state_[kStrokePlane], state_[kStrokePlaneRate]);
}

}  // namespace hoverlab::cfd
