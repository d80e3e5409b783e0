// The study's stability derivatives with the Navier–Stokes solver as the aerodynamics (MODEL.md,
// "Derivatives are computed, not guessed"): the same central differences as the quasi-steady ones
// (sim/flight/derivatives.h, CentralDifferenceDerivatives), with each cycle mean from a CFD run.
//
// One run: the case's moth starts from rest in the hover posture and moves steadily (moth_case.h,
// "prescribed"): the hinge at the lab velocity R(θ_w0) (u, w), with (u, w) the hinge velocity in
// the stroke-plane frame (the inverse of u = cos θ_w v_x + sin θ_w v_z, w = −sin θ_w v_x +
// cos θ_w v_z in two_body_dynamics.h), and body and stroke plane pitching together at q about the
// hinge. The wings' force, rotated into the current stroke-plane frame, and their pitch moment
// about the hinge are averaged over the last of N wingbeats (the first is the start-up of the
// flow from rest). These are what the quasi-steady derivatives measure: the wing pair alone (the
// blade elements have no body); the body's cycle means are reported beside them.
// Or (CfdDerivativeOptions::developed_wingbeats) every run continues from the hover flow developed
// over a few wingbeats, so that the means are of a wake that has grown, not of the second wingbeat
// after a start from rest.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <vector>

#include "sim/cfd/case_file.h"
#include "sim/cfd/flow_state.h"
#include "sim/cfd/moth_bodies.h"
#include "sim/flight/derivatives.h"
#include "sim/model/moth_model.h"

namespace hoverlab::cfd {

struct CfdDerivativeOptions : DerivativeSteps {
  // Larger than MODEL.md's 0.01 m/s and 0.01 rad/s, because at 64³ (data/cases/
  // moth_hover_fixed.json) the cycle means of nearly identical runs scatter by σ ≈ 8e-5 N in F_s
  // and ≈ 1.6e-6 N·m in M (the wings cut the cells a little differently; the runs are
  // deterministic): the even parts (F(+δ) + F(−δ))/2 − F(0) of the ± pairs, which a smooth
  // response keeps below 1e-6 N at 0.01 m/s, are of that size, and the ±0.01 m/s u-response
  // (X_u δ ≈ 4e-5 N) is below it. A central difference carries σ/(√2 δ): measured with δ = 0.05,
  // 0.1 and 0.3 m/s (0.5, 1, 3 rad/s), the u- and q-derivatives agree with each other within it
  // and reach the quasi-steady signs with S/N ≥ 3 only at 0.3 m/s and 3 rad/s (q L ≈ 0.15 m/s at
  // the wingtip, 4 % of the wings' speed; the quasi-steady derivatives change by < 1 % from 0.01
  // to 0.3 m/s and 3 rad/s). The w-response bends (Z_w −3.1e-3 at 0.1 m/s, −2.1e-3 at 0.3: a
  // descent of 0.3 m/s meets the wake's ≈ 0.5–0.7 m/s downwash), so w keeps 0.1 m/s.
  // The tables: data/cases/PROVENANCE.md.
  CfdDerivativeOptions() {
    delta_u_m_s = 0.3;
    delta_w_m_s = 0.1;
    delta_q_rad_s = 3.0;
  }
  int wingbeats = 2;   // per run; the cycle mean is over the last (≥ 2: the first is start-up)
  // 0: every run starts from rest. N > 0: the hover flow first develops over N wingbeats, and all
  // seven runs (the trim's too, so that the seven means are of the same age of the wake) continue
  // from it for `wingbeats` wingbeats each, their motions starting there from the hover posture
  // (the perturbation starts at once; its start-up falls in the first of them, outside the mean).
  int developed_wingbeats = 0;
  void Check() const;  // throws InputError
};

// HOVER (the case's moth) in the prescribed motion with hinge velocity (u, w) in the stroke-plane
// frame and pitch rate q, from the hover posture (the initial tilt is kept; the derivatives'
// reference state has none).
MothCfdSetup PerturbedMothSetup(const MothCfdSetup& hover, const MothModel& model, const BodyMotion& motion);

// A result whose defaults read as "not run".
struct CfdCycleMean {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  BodyMotion motion;
  bool finite = false;  // the flow stayed finite through the whole run
  // (F̄_s,x, F̄_s,z, M̄) in N, N, N·m over the last wingbeat: stroke-plane frame, nose-up moment
  // about the hinge; the wings (what the derivatives use) and the body.
  Eigen::Vector3d wings = Eigen::Vector3d::Constant(kNaN);
  Eigen::Vector3d body = Eigen::Vector3d::Constant(kNaN);
  long steps = 0;     // steps taken
  double wall_s = 0;  // the run's wall time
  MothPlacement end_placement;  // where the moth was at the last step
};

// Runs case C (which has a moth) with its moth in MOTION (PerturbedMothSetup) for WINGBEATS
// wingbeats of MODEL: from rest, or, given FROM, continuing from that flow (a fixed or prescribed
// moth's field at step n, as RunCfdCycleMean leaves it in END_STATE), the motion starting at tⁿ from the
// hover posture. END_STATE (may be null) receives the flow at the end. C's time step divides the
// wingbeat (asserted: callers check input).
CfdCycleMean RunCfdCycleMean(const CfdCase& c, const MothModel& model, const BodyMotion& motion, int wingbeats,
                             const FlowState* from = nullptr, FlowState* end_state = nullptr);

struct CfdDerivativesSummary {
  AeroDerivatives derivatives;     // aero "cfd"; meaningful only when completed
  CfdCycleMean developed;          // the developing hover flow (developed_wingbeats > 0), its last wingbeat
  std::vector<CfdCycleMean> runs;  // trim, +δu, −δu, +δw, −δw, +δq, −δq, as far as they went
  bool completed = false;          // all seven runs stayed finite
};

// After each run: its index (0-based; −1 for the developing hover flow), the number of runs, and
// its result.
using CfdRunProgress = std::function<void(int run, int runs, const CfdCycleMean& result)>;

// The seven runs and the central differences. A run that goes non-finite ends the procedure
// (completed false; the remaining runs are not made).
CfdDerivativesSummary CfdDerivatives(const CfdCase& c, const MothModel& model, const CfdDerivativeOptions& options,
                                     const CfdRunProgress& progress = {});

}  // namespace hoverlab::cfd
