#include "sim/flight/flight_run.h"

#include <algorithm>
#include <cmath>

#include "sim/flight/closed_loop.h"
#include "sim/flight/stability_measure.h"

namespace hoverlab {
namespace {

FlightSample SampleOf(const ClosedLoopFlight<double>& loop) {
  const FlightDynamics<double> d = loop.Current();
  const FlightState<double>& y = loop.state();
  return {loop.time_s(),         y[kHingeX],      y[kHingeZ], y[kBodyPitch], y[kStrokePlane], d.u_m_s, d.w_m_s,
          loop.ControlTorque(d), d.aero_moment_Nm};
}

}  // namespace

FlightRun RunFlight(const ReducedModel& model, const ControllerSettings& controller,
                    const Perturbation<double>& perturbation, const FlightRunOptions& options) {
  const int steps = static_cast<int>(std::lround(options.duration_wingbeats * options.steps_per_wingbeat));
  const double h = model.period_s / options.steps_per_wingbeat;
  ClosedLoopFlight<double> loop(model, controller.type, GainsInSi(controller, model), perturbation, h, steps);
  const FlightState<double> y0 = loop.state();
  CycleMeans stroke(options.steps_per_wingbeat), body(options.steps_per_wingbeat);
  FlightRun run;
  if (options.record) {
    run.samples.reserve(steps + 1);
    run.samples.push_back(SampleOf(loop));
  }
  stroke.Add(y0[kStrokePlane]);
  body.Add(y0[kBodyPitch]);
  bool diverged = false;
  for (int n = 0; n < steps; ++n) {
    loop.Step();
    const FlightState<double>& y = loop.state();
    if (!y.allFinite() || std::abs(y[kBodyPitch] - y0[kBodyPitch]) > options.divergence_cap_rad ||
        std::abs(y[kStrokePlane] - y0[kStrokePlane]) > options.divergence_cap_rad) {
      diverged = true;
      break;
    }
    if (options.record) run.samples.push_back(SampleOf(loop));
    stroke.Add(y[kStrokePlane]);
    body.Add(y[kBodyPitch]);
  }
  run.steps = loop.steps();
  run.stroke_plane_means_rad = stroke.means();
  run.body_pitch_means_rad = body.means();
  run.peak_tilt_rad = PeakDeviationFromFirst(run.stroke_plane_means_rad);
  run.peak_body_tilt_rad = PeakDeviationFromFirst(run.body_pitch_means_rad);
  run.diverged = diverged;
  if (diverged) {
    // The tilt where it stopped counts too (the last finite one against the first wingbeat's mean,
    // or against the start before a wingbeat was complete).
    run.diverged_at_s = loop.time_s();
    const FlightState<double>& y = loop.state();
    const double ref_w = run.stroke_plane_means_rad.empty() ? y0[kStrokePlane] : run.stroke_plane_means_rad[0];
    const double ref_b = run.body_pitch_means_rad.empty() ? y0[kBodyPitch] : run.body_pitch_means_rad[0];
    const double tilt_w =
        std::isfinite(y[kStrokePlane]) ? std::abs(y[kStrokePlane] - ref_w) : options.divergence_cap_rad;
    const double tilt_b = std::isfinite(y[kBodyPitch]) ? std::abs(y[kBodyPitch] - ref_b) : options.divergence_cap_rad;
    run.peak_tilt_rad = std::isnan(run.peak_tilt_rad) ? tilt_w : std::max(run.peak_tilt_rad, tilt_w);
    run.peak_body_tilt_rad = std::isnan(run.peak_body_tilt_rad) ? tilt_b : std::max(run.peak_body_tilt_rad, tilt_b);
  }
  return run;
}

}  // namespace hoverlab
