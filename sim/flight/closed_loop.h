// The closed loop of MODEL.md integrated with the classical fourth-order Runge–Kutta method at a
// fixed step h:  y_{n+1} = y_n + h/6 (k1 + 2 k2 + 2 k3 + k4), k_i = f(t_n + c_i h, Y_i), c = (0, ½, ½, 1).
// f is the two-body dynamics (two_body_dynamics.h) with the hinge torque of the controller
// (controller.h) and the perturbation pulse (perturbation.h). The neurosensory controller reads
// θ_w and θ̇_w at t − t_C and t − t_V from a history of the nodes (delay_buffer.h); inside a stage the
// last interval ends at the stage's own state, so the delayed terms are continuous in t_C and t_V
// and a zero latency is the undelayed controller. Templated on the scalar (scalar.h); the model
// is constant and shared, the state is this object's own.
#pragma once

#include "sim/flight/controller.h"
#include "sim/flight/delay_buffer.h"
#include "sim/flight/perturbation.h"
#include "sim/flight/two_body_dynamics.h"

namespace hoverlab {

template <typename T>
class ClosedLoopFlight {
 public:
  // EXPECTED_STEPS only reserves the history.
  ClosedLoopFlight(const ReducedModel& model, ControllerType type, const NeurosensoryGains<T>& gains,
                   const Perturbation<T>& perturbation, double step_s, int expected_steps = 0)
      : model_(model),
        type_(type),
        mode_(HingeModeOf(type)),
        gains_(gains),
        perturbation_(perturbation),
        step_s_(step_s),
        history_(step_s),
        state_(InitialState(model, type, perturbation)) {
    history_.Reserve(expected_steps + 1);
    history_.Push(state_[kStrokePlane], state_[kStrokePlaneRate]);
  }

  // The hover posture, tilted by the perturbation's initial pitch-up, the hinge moving at its
  // release velocity (at rest by default).
  static FlightState<T> InitialState(const ReducedModel& model, ControllerType type,
                                     const Perturbation<T>& perturbation) {
    FlightState<T> y = FlightState<T>::Zero();
    y[kBodyPitch] = model.body_pitch0_rad + perturbation.initial_tilt_rad;
    y[kStrokePlane] = model.stroke_plane0_rad + T(0);
    if (type != ControllerType::kIdealised) y[kStrokePlane] += perturbation.initial_tilt_rad;
    y[kHingeXRate] = perturbation.release_velocity_m_s.x();
    y[kHingeZRate] = perturbation.release_velocity_m_s.y();
    return y;
  }

  void Step() {
    const double t = time_s(), h = step_s_;
    const FlightState<T> k1 = Evaluate(t, state_, 0.0).derivative;
    const FlightState<T> k2 = Evaluate(t + 0.5 * h, state_ + (0.5 * h) * k1, 0.5 * h).derivative;
    const FlightState<T> k3 = Evaluate(t + 0.5 * h, state_ + (0.5 * h) * k2, 0.5 * h).derivative;
    const FlightState<T> k4 = Evaluate(t + h, state_ + h * k3, h).derivative;
    state_ += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    ++steps_;
    history_.Push(state_[kStrokePlane], state_[kStrokePlaneRate]);
  }

  int steps() const { return steps_; }
  double step_s() const { return step_s_; }
  double time_s() const { return steps_ * step_s_; }
  const FlightState<T>& state() const { return state_; }
  // Torques and hinge velocity at the current node, as the next step's first stage sees them.
  FlightDynamics<T> Current() const { return Evaluate(time_s(), state_, 0.0); }
  // T_C = T_h − T_wb*.
  T ControlTorque(const FlightDynamics<T>& dynamics) const {
    return dynamics.hinge_torque_Nm - model_.trim_hinge_torque_Nm;
  }

 private:
  // f(t, y) for a stage AHEAD_S after the newest node of the history.
  FlightDynamics<T> Evaluate(double t, const FlightState<T>& y, double ahead_s) const {
    T hinge_torque = T(0);
    if (type_ == ControllerType::kNeurosensory) {
      const T& angle = y[kStrokePlane];
      const T& rate = y[kStrokePlaneRate];
      const T delayed_rate = history_.Lookup(gains_.t_C_s, ahead_s, angle, rate).rate;
      const T delayed_angle = history_.Lookup(gains_.t_V_s, ahead_s, angle, rate).value;
      hinge_torque = model_.trim_hinge_torque_Nm +
                     NeurosensoryTorque(gains_, delayed_rate, delayed_angle, model_.stroke_plane0_rad);
    }
    return EvaluateFlightDynamics(model_, y, mode_, hinge_torque, PulseLoad(perturbation_, t), t);
  }

  const ReducedModel& model_;
  ControllerType type_;
  HingeMode mode_;
  NeurosensoryGains<T> gains_;
  Perturbation<T> perturbation_;
  double step_s_;
  DelayBuffer<T> history_;
  FlightState<T> state_;
  int steps_ = 0;
};

}  // namespace hoverlab
