// The perturbations of MODEL.md (a vortex-ring encounter, reduced to what the model can feel):
//   - an initial pitch-up Δ of body and wings together: θ_b(0) = θ_b0 + Δ, θ_w(0) = θ_w0 + Δ, at
//     rest (with the idealised controller the stroke plane is held at θ_w0, so only the body tilts)
//     or with the hinge released at a lab velocity v₀ (a moth flown with the time-periodic loads
//     and released at rest at phase 0 drifts at minus the wingbeat mean of its within-wingbeat
//     velocity oscillation; released at that velocity it does not; ZeroDriftReleaseVelocity);
//   - a force and moment pulse added to the aerodynamics at the hinge,
//       (F, M)(t) = (F_pulse, M_pulse) sin²(π (t − t_0)/w)  for t_0 ≤ t ≤ t_0 + w, zero otherwise,
//     so that the amplitude is the peak, the impulse is amplitude × w/2, and the load is C¹ in time
//     and in t_0 and w (a fitter can differentiate with respect to them).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "sim/flight/scalar.h"
#include "sim/flight/two_body_dynamics.h"

namespace hoverlab {

template <typename T>
struct Perturbation {
  T initial_tilt_rad = T(0);
  Eigen::Matrix<T, 2, 1> release_velocity_m_s = Eigen::Matrix<T, 2, 1>::Zero();  // hinge, lab (x, z), at t = 0
  Eigen::Matrix<T, 2, 1> pulse_force_in_lab_N = Eigen::Matrix<T, 2, 1>::Zero();
  T pulse_moment_Nm = T(0);
  T pulse_onset_s = T(0);
  T pulse_width_s = T(0);  // 0: no pulse
};

template <typename T>
ExternalLoad<T> PulseLoad(const Perturbation<T>& perturbation, double time_s) {
  using std::sin;
  ExternalLoad<T> load;
  if (!(ValueOf(perturbation.pulse_width_s) > 0)) return load;
  const T phase = (time_s - perturbation.pulse_onset_s) / perturbation.pulse_width_s;
  if (ValueOf(phase) <= 0 || ValueOf(phase) >= 1) return load;
  const T bump = sin(std::numbers::pi * phase);
  const T shape = bump * bump;
  load.force_in_lab_N = perturbation.pulse_force_in_lab_N * shape;
  load.moment_Nm = perturbation.pulse_moment_Nm * shape;
  return load;
}

}  // namespace hoverlab
