// The reduced model as a function from the fit's parameters to the two measured series: body pitch
// θ_b and stroke-plane angle θ_w at the sample times of a trial. The parameters are one vector in
// units chosen so that each is of order one (the normalised gains and latencies of paper Eqs.
// 16–17, the perturbation in wingbeats, degrees, m g and m g L):
//
//   G_C* = G_C/(m g L T), G_V* = G_V/(m g L), t_C* = t_C/T, t_V* = t_V/T,
//   initial tilt Δ (deg), pulse moment M_p/(m g L), onset and width in wingbeats, pulse force F_p/(m g),
//   and two observation offsets (deg): the measured hover posture minus the model's set points,
//   θ_b,measured = θ_b + δ_b and β_measured = θ_w + δ_w.
//
// The simulation is ClosedLoopFlight (sim/flight/closed_loop.h) with the neurosensory controller,
// templated on the scalar so that Ceres differentiates through the integrator and the delay buffer,
// latencies included. Between nodes t_k and t_k + h a sample is the cubic Hermite interpolant of the
// angle with the state's own rates at both ends (fourth order, like the RK4 step itself).
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "sim/flight/closed_loop.h"
#include "sim/flight/reduced_model.h"
#include "sim/flight/scalar.h"

namespace hoverlab {

enum FitParameter : int {
  kRateGainStar = 0,     // G_C*
  kAngleGainStar,        // G_V*
  kRateLatencyStar,      // t_C*
  kAngleLatencyStar,     // t_V*
  kInitialTiltDeg,       // Δ
  kPulseMomentStar,      // M_p / (m g L)
  kPulseOnsetWingbeats,  // t_0 / T
  kPulseWidthWingbeats,  // w / T
  kPulseForceXStar,      // F_p,x / (m g)
  kPulseForceZStar,      // F_p,z / (m g)
  kBodyPitchOffsetDeg,   // δ_b
  kStrokePlaneOffsetDeg, // δ_w
  kFitParameterCount
};

using FitVector = std::array<double, kFitParameterCount>;

struct FitParameterInfo {
  const char* key;  // in fit.json, in the units above
  double lower, upper;  // bounds of the search
};

// Keys and bounds. The gains' bounds are the scenario file's (sim/flight/scenario.h); a pulse is at
// least a tenth of a wingbeat wide so that the fixed step (a fiftieth) resolves it.
inline const std::array<FitParameterInfo, kFitParameterCount>& FitParameters() {
  static const std::array<FitParameterInfo, kFitParameterCount> info{{
      {"G_C_star", 0.0, 1.0},
      {"G_V_star", 0.0, 20.0},
      {"t_C_star", 0.0, 100.0},
      {"t_V_star", 0.0, 100.0},
      {"initial_tilt_deg", -60.0, 60.0},
      {"pulse_moment_star", -1.0, 1.0},
      {"pulse_onset_wingbeats", 0.0, 1e4},
      {"pulse_width_wingbeats", 0.1, 100.0},
      {"pulse_force_x_star", -2.0, 2.0},
      {"pulse_force_z_star", -2.0, 2.0},
      {"body_pitch_offset_deg", -90.0, 90.0},
      {"stroke_plane_offset_deg", -90.0, 90.0},
  }};
  return info;
}

// Past this departure from the set point (rad) a simulation counts as diverged: the linearised
// aerodynamics mean nothing there and a fit must not follow it.
inline constexpr double kFitDivergenceRad = std::numbers::pi / 2;

// Samples the model at TIMES_S (seconds from the start of the trial, ascending, ≥ 0) into BODY and
// STROKE (radians, offsets included). Returns false when the run leaves the model's range
// (non-finite, or tilted past kFitDivergenceRad).
template <typename T>
bool SimulatePitch(const ReducedModel& model, const T* p, int steps_per_wingbeat, const std::vector<double>& times_s,
                   T* body, T* stroke) {
  constexpr double kRad = std::numbers::pi / 180.0;
  const double period = model.period_s, mgL = model.angle_gain_scale(), mg = model.total_mass_kg() * model.gravity_m_s2;
  NeurosensoryGains<T> gains;
  gains.G_C = p[kRateGainStar] * model.rate_gain_scale();
  gains.G_V = p[kAngleGainStar] * mgL;
  gains.t_C_s = p[kRateLatencyStar] * period;
  gains.t_V_s = p[kAngleLatencyStar] * period;
  Perturbation<T> perturbation;
  perturbation.initial_tilt_rad = p[kInitialTiltDeg] * kRad;
  perturbation.pulse_moment_Nm = p[kPulseMomentStar] * mgL;
  perturbation.pulse_onset_s = p[kPulseOnsetWingbeats] * period;
  perturbation.pulse_width_s = p[kPulseWidthWingbeats] * period;
  perturbation.pulse_force_in_lab_N << p[kPulseForceXStar] * mg, p[kPulseForceZStar] * mg;

  const double h = period / steps_per_wingbeat;
  const int steps = times_s.empty() ? 0 : static_cast<int>(std::ceil(times_s.back() / h - 1e-9));
  ClosedLoopFlight<T> loop(model, ControllerType::kNeurosensory, gains, perturbation, h, steps);
  FlightState<T> previous = loop.state();
  const T body_offset = p[kBodyPitchOffsetDeg] * kRad, stroke_offset = p[kStrokePlaneOffsetDeg] * kRad;
  const auto hermite = [h](double s, const T& y0, const T& m0, const T& y1, const T& m1) {
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * y0 + (h * (s3 - 2 * s2 + s)) * m0 + (-2 * s3 + 3 * s2) * y1 + (h * (s3 - s2)) * m1;
  };
  for (std::size_t i = 0; i < times_s.size(); ++i) {
    while (loop.time_s() < times_s[i] - 1e-12) {
      previous = loop.state();
      loop.Step();
      const FlightState<T>& y = loop.state();
      if (!std::isfinite(ValueOf(y[kBodyPitch])) || !std::isfinite(ValueOf(y[kStrokePlane])) ||
          std::abs(ValueOf(y[kBodyPitch]) - model.body_pitch0_rad) > kFitDivergenceRad ||
          std::abs(ValueOf(y[kStrokePlane]) - model.stroke_plane0_rad) > kFitDivergenceRad) {
        return false;
      }
    }
    const FlightState<T>& y = loop.state();
    if (loop.steps() == 0) {
      body[i] = y[kBodyPitch] + body_offset;
      stroke[i] = y[kStrokePlane] + stroke_offset;
      continue;
    }
    const double s = 1.0 - (loop.time_s() - times_s[i]) / h;  // in [0, 1] within the last step
    body[i] = hermite(s, previous[kBodyPitch], previous[kBodyPitchRate], y[kBodyPitch], y[kBodyPitchRate]) + body_offset;
    stroke[i] = hermite(s, previous[kStrokePlane], previous[kStrokePlaneRate], y[kStrokePlane], y[kStrokePlaneRate]) +
                stroke_offset;
  }
  return true;
}

}  // namespace hoverlab
