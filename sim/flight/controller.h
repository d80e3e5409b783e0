// The three controllers of MODEL.md, i.e. what the hinge torque T_h = T_wb* + T_C is:
//
//   open loop      the wings are locked to the body (θ_w − θ_b fixed); T_C is the locking torque;
//   idealised      the stroke plane is held at θ_w0 in the lab (paper Eqs. 12–14: zero latency,
//                  infinite gain); T_C is the torque that holds it;
//   neurosensory   paper Eq. 15, with the visual latency t_V in the visual term:
//                    T_C(t) = G_C (ω* − θ̇_w(t − t_C)) + G_V (θ* − θ_w(t − t_V)),  ω* = 0, θ* = θ_w0.
//
// Gains and latencies are given normalised (paper Eqs. 16–17, DESIGN.md §3):
//   G_C* = G_C / (m g L T),   G_V* = G_V / (m g L),   t_C* = t_C / T,   t_V* = t_V / T.
#pragma once

#include <string>

#include "sim/flight/reduced_model.h"
#include "sim/flight/two_body_dynamics.h"

namespace hoverlab {

enum class ControllerType { kOpenLoop, kIdealised, kNeurosensory };

// "open_loop", "idealised", "neurosensory".
std::string ControllerTypeName(ControllerType type);
HingeMode HingeModeOf(ControllerType type);

struct ControllerSettings {
  ControllerType type = ControllerType::kNeurosensory;
  double G_C_star = 0;  // rate gain, normalised by m g L T
  double G_V_star = 0;  // angle gain, normalised by m g L
  double t_C_star = 0;  // mechanosensory latency, wingbeats
  double t_V_star = 0;  // visual latency, wingbeats
};

// Gains in SI: G_C in N·m/(rad/s), G_V in N·m/rad, latencies in s.
template <typename T>
struct NeurosensoryGains {
  T G_C = T(0), G_V = T(0), t_C_s = T(0), t_V_s = T(0);
};

NeurosensoryGains<double> GainsInSi(const ControllerSettings& settings, const ReducedModel& model);

// Paper Eq. 15 with ω* = 0, given the delayed rate θ̇_w(t − t_C) and angle θ_w(t − t_V).
template <typename T>
T NeurosensoryTorque(const NeurosensoryGains<T>& gains, const T& delayed_rate, const T& delayed_angle,
                     double reference_angle_rad) {
  return gains.G_C * (0.0 - delayed_rate) + gains.G_V * (reference_angle_rad - delayed_angle);
}

}  // namespace hoverlab
