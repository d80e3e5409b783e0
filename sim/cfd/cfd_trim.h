// The CFD's own trim of the moth: MODEL.md's reference state (hover at rest in the posture θ_b0,
// θ_w0, the cycle-mean lab force (0, m g), no pitch moment about the centre of mass) with the
// Navier–Stokes cycle means of the fixed-body hover case in place of the quasi-steady ones
// (sim/flight/trim.h), so that the free cases start from an equilibrium of the discrete moth.
//
// The quasi-steady trim adjusts three kinematic parameters (stroke amplitude, mean feathering,
// mean stroke position). At the resolutions this machine runs, the CFD's wings carry about half of
// the quasi-steady force (0.53 at 64³, 0.63–0.67 at 128³: a resolution error of the thin wings,
// data/cases/PROVENANCE.md), and the amplitude that would make it up (× ≈ 1.4) is out of reach: the
// trimmed moth already sweeps 142° peak to peak. So the CFD trim keeps the amplitude and takes the
// weight as what the discrete wings carry: m = F̄_z / g, every mass of the model (body and wings)
// scaled by one factor, so the centre of mass, the inertias' ratios and each force's ratio to the
// inertia that resists it stay as they were if the discrete wings are short by one factor
// throughout. It adjusts the other two parameters (default feathering.mean, positional.mean) for
// F̄_x = 0 and M̄_cm = 0. The forces are the wings' and the body's (the free moth feels both).
//
// Each iterate is one fixed-body hover run from rest (`wingbeats`, the mean over the last; the
// first is the flow's start-up). The 2×2 Jacobian starts as the quasi-steady one scaled by the
// CFD's lift over the quasi-steady lift and is updated by Broyden's rule. Converged when
// |F̄_x| ≤ tol·F̄_z and |M̄_cm| ≤ tol·F̄_z·L; the default 0.01 is about the scatter of the
// CFD's cycle means between nearly identical runs (σ ≈ 1 % of |F̄_s|, cfd_derivatives.h).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "sim/cfd/case_file.h"
#include "sim/cfd/cfd_derivatives.h"
#include "sim/model/moth_model.h"

namespace hoverlab::cfd {

struct CfdTrimOptions {
  std::vector<std::string> parameters = {"feathering.mean", "positional.mean"};  // exactly two
  int wingbeats = 3;       // per run, from rest; the mean is over the last (≥ 2)
  int max_iterations = 6;  // CFD runs at most
  double tolerance = 0.01;
  double max_step_rad = 0.0873;  // 5°: largest change of a parameter in one iterate
  void Check(const MothModel& model) const;  // throws InputError (a bad parameter name, counts)
};

struct CfdTrimIterate {
  std::vector<double> parameters;  // radians, in CfdTrimOptions::parameters order
  CfdCycleMean run;                // the hover run: wings and body, stroke-plane frame
  // Wings + body: lab force (F̄_x, F̄_z) N and the pitch moment about the centre of mass N·m.
  Eigen::Vector3d quantities = Eigen::Vector3d::Constant(CfdCycleMean::kNaN);
  double mass_kg = CfdCycleMean::kNaN;  // F̄_z / g, what the wings carry
  Eigen::Vector2d scaled_residual = Eigen::Vector2d::Constant(CfdCycleMean::kNaN);  // F̄_x/F̄_z, M̄_cm/(F̄_z L)
};

struct CfdTrimSummary {
  std::vector<CfdTrimIterate> iterates;
  bool converged = false;
  bool finite = true;   // every run stayed finite and lifted (F̄_z > 0)
  MothModel trimmed;    // the last iterate's parameters and masses (meaningful when converged)
  double mass_scale = CfdCycleMean::kNaN;  // trimmed mass over the model's
};

// One hover run of MODEL (its cycle means), as CfdTrim makes them with RunCfdCycleMean; a test
// passes another aerodynamics.
using HoverRun = std::function<CfdCycleMean(const MothModel& model)>;
using CfdTrimProgress = std::function<void(int iterate, const CfdTrimIterate& result)>;

// The iteration above with RUN as the aerodynamics.
CfdTrimSummary TrimToWhatTheWingsCarry(const MothModel& model, const CfdTrimOptions& options, const HoverRun& run,
                                       const CfdTrimProgress& progress = {});

// With the hover of case C (which has a moth, held fixed: its motion is taken as fixed).
CfdTrimSummary CfdTrim(const CfdCase& c, const MothModel& model, const CfdTrimOptions& options,
                       const CfdTrimProgress& progress = {});

// MODEL with every mass (the whole moth's and the wings') multiplied by SCALE.
MothModel WithMassesScaled(const MothModel& model, double scale);

}  // namespace hoverlab::cfd
