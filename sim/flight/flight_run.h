// One simulation of the reduced model (double precision): the closed loop stepped for a number of
// wingbeats, the time series if asked for, the cycle means, the stability measure
// (stability_measure.h) and whether it diverged — a non-finite state, or the body or the stroke
// plane tilted past a cap from its initial angle. A diverged run stops there and says so; its
// peak tilt is the largest seen, not a clipped value.
#pragma once

#include <limits>
#include <numbers>
#include <vector>

#include "sim/flight/controller.h"
#include "sim/flight/perturbation.h"
#include "sim/flight/reduced_model.h"

namespace hoverlab {

struct FlightRunOptions {
  double duration_wingbeats = 20;
  int steps_per_wingbeat = 50;                       // h = T / steps_per_wingbeat
  double divergence_cap_rad = std::numbers::pi / 2;  // |θ − θ(0)| past this ends the run
  bool record = true;                                // keep the time series (one sample per node)
};

struct FlightSample {
  double time_s = 0, hinge_x_m = 0, hinge_z_m = 0, body_pitch_rad = 0, stroke_plane_rad = 0;
  double u_m_s = 0, w_m_s = 0;   // hinge velocity in the stroke-plane frame
  double control_torque_Nm = 0;  // T_C
  double aero_moment_Nm = 0;     // M_a (trim M* included)
};

struct FlightRun {
  std::vector<FlightSample> samples;
  std::vector<double> stroke_plane_means_rad, body_pitch_means_rad;      // per completed wingbeat
  double peak_tilt_rad = std::numeric_limits<double>::quiet_NaN();       // max |β̄_n − β̄_0|
  double peak_body_tilt_rad = std::numeric_limits<double>::quiet_NaN();  // the same for θ_b
  bool diverged = true;                                                  // until a run completes
  double diverged_at_s = std::numeric_limits<double>::quiet_NaN();
  int steps = 0;
};

FlightRun RunFlight(const ReducedModel& model, const ControllerSettings& controller,
                    const Perturbation<double>& perturbation, const FlightRunOptions& options);

}  // namespace hoverlab
