#include "sim/cfd/cfd_derivatives.h"

#include <cassert>
#include <chrono>
#include <cmath>

#include "core/input_error.h"
#include "sim/cfd/moth_flow.h"

namespace hoverlab::cfd {

void CfdDerivativeOptions::Check() const {
  DerivativeSteps::Check();
  if (wingbeats < 2)
    throw InputError("wingbeats: expected at least 2 (the first wingbeat is the start-up of the flow or of the motion)");
  if (developed_wingbeats < 0) throw InputError("developed wingbeats: expected 0 (from rest) or more");
}

MothCfdSetup PerturbedMothSetup(const MothCfdSetup& hover, const MothModel& model, const BodyMotion& motion) {
  MothCfdSetup s = hover;
  s.motion = MothCfdSetup::Motion::kPrescribed;
  s.controller = {};
  // lab_from_stroke_plane at t = 0: R(θ_w0) (u, w).
  const double theta = PrescribedPlacement(model, hover, 0).stroke_plane_rad;
  const double c = std::cos(theta), sn = std::sin(theta);
  s.velocity_m_s = Eigen::Vector2d(c * motion.u_m_s - sn * motion.w_m_s, sn * motion.u_m_s + c * motion.w_m_s);
  s.pitch_rate_rad_s = motion.q_rad_s;
  return s;
}

CfdCycleMean RunCfdCycleMean(const CfdCase& c, const MothModel& model, const BodyMotion& motion, int wingbeats,
                             const FlowState* from, FlowState* end_state) {
  assert(c.moth && wingbeats >= 1);
  const auto start = std::chrono::steady_clock::now();
  const long per_beat = std::lround(model.period_s / c.options.dt_s);
  assert(per_beat >= 1 && std::abs(model.period_s / c.options.dt_s - static_cast<double>(per_beat)) < 1e-6);
  const Grid grid = c.MakeGrid();
  MothCfdSetup setup = PerturbedMothSetup(*c.moth, model, motion);
  if (from != nullptr) setup.motion_start_s = static_cast<double>(from->step) * c.options.dt_s;
  MothFlow flow(grid, c.boundaries, c.options, model, setup);
  if (from != nullptr) {
    flow.Resume(*from, flow.MotionRecord());
  } else {
    SetInitialCondition(c, grid, &flow.solver().state());
    flow.Start();
  }
  CfdCycleMean result;
  result.motion = motion;
  const long steps = wingbeats * per_beat, first_averaged = steps - per_beat + 1;
  Eigen::Vector3d wings = Eigen::Vector3d::Zero(), body = Eigen::Vector3d::Zero();
  bool finite = true;
  for (long n = 1; n <= steps && finite; ++n) {
    const MothStepRecord r = flow.Step();
    result.steps = n;
    finite = r.flow.finite && r.force_N.allFinite();
    if (n < first_averaged) continue;
    // stroke_plane_from_lab = R(θ_w)ᵀ, at the step's own stroke-plane angle.
    const double theta = r.placement_now.stroke_plane_rad;
    const double cw = std::cos(theta), sw = std::sin(theta);
    auto in_stroke_plane = [&](const Eigen::Vector3d& f, double moment) {
      return Eigen::Vector3d(cw * f.x() + sw * f.z(), -sw * f.x() + cw * f.z(), moment);
    };
    wings += in_stroke_plane(r.parts[kMothLeftWing].force_N + r.parts[kMothRightWing].force_N, r.loads.wing_moment_Nm);
    body += in_stroke_plane(r.parts[kMothBody].force_N, r.loads.body_moment_Nm);
  }
  result.finite = finite;
  if (finite) {
    result.wings = wings / static_cast<double>(per_beat);
    result.body = body / static_cast<double>(per_beat);
  }
  result.end_placement = flow.placement();
  if (end_state != nullptr) *end_state = flow.solver().state();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

CfdDerivativesSummary CfdDerivatives(const CfdCase& c, const MothModel& model, const CfdDerivativeOptions& options,
                                     const CfdRunProgress& progress) {
  options.Check();
  constexpr int kRuns = 7;
  CfdDerivativesSummary summary;
  bool diverged = false;
  FlowState developed;
  const FlowState* from = nullptr;
  if (options.developed_wingbeats > 0) {
    summary.developed = RunCfdCycleMean(c, model, BodyMotion{}, options.developed_wingbeats, nullptr, &developed);
    diverged = !summary.developed.finite;
    if (progress) progress(-1, kRuns, summary.developed);
    from = &developed;
  }
  auto mean = [&](const BodyMotion& motion) {
    if (diverged) return Eigen::Vector3d::Constant(CfdCycleMean::kNaN).eval();
    summary.runs.push_back(RunCfdCycleMean(c, model, motion, options.wingbeats, from));
    const CfdCycleMean& run = summary.runs.back();
    diverged = !run.finite;
    if (progress) progress(static_cast<int>(summary.runs.size()) - 1, kRuns, run);
    return run.wings;
  };
  summary.derivatives = CentralDifferenceDerivatives(mean, options);
  summary.derivatives.aero = "cfd";
  summary.derivatives.model = model.path;
  summary.completed = !diverged && static_cast<int>(summary.runs.size()) == kRuns;
  return summary;
}

}  // namespace hoverlab::cfd
