// Trim of the quasi-steady moth: adjust the model's named kinematic parameters (trim_parameters,
// e.g. stroke amplitude, mean feathering, mean stroke position) so that at rest, with body and
// stroke plane at the hover posture (θ_b0, θ_w0), the cycle-mean aerodynamic force in the lab is
// (0, m g) and the cycle-mean pitch moment about the centre of mass vanishes:
//
//   F_lab = R(θ_w0) F̄_s = (0, m g),    M̄_cm = M̄_h + (r_h − r_cm) × F_lab = 0,
//
// with r_h − r_cm = −(m_b R(θ_b0) d_b + m_w R(θ_w0) d_w)/m (mass_properties.h). Three residuals
// scaled by m g (forces) and m g L (moment), solved with Ceres (Levenberg–Marquardt, central
// numeric differences; each residual is a full cycle average).
#pragma once

#include <string>
#include <vector>

#include "sim/flight/quasi_steady.h"
#include "sim/model/moth_model.h"

namespace hoverlab {

struct TrimOptions {
  int cycle_samples = 512;  // see derivatives.h on the convergence of cycle means
  int max_iterations = 50;
  double tolerance = 1e-6;  // largest scaled residual (|F_X|/mg, |F_Z − mg|/mg, |M|/(mgL)) counted as trimmed
  QuasiSteadyOptions aero;
};

struct TrimSummary {
  bool converged = false;
  std::string report = "trim was not run";
  int iterations = 0;
  std::vector<double> initial_parameters, final_parameters;  // radians, in trim_parameters order
  Eigen::Vector2d mean_force_lab_N = Eigen::Vector2d::Zero();  // (X, Z) of the trimmed model
  double mean_moment_cm_Nm = 0;
  double weight_N = 0;
};

// The three cycle-mean quantities trim drives to (0, m g, 0): lab force (X, Z) and the pitch
// moment about the centre of mass.
Eigen::Vector3d TrimQuantities(const MothModel& model, const TrimOptions& options);
// The same three from a cycle-mean force F̄_s (stroke-plane frame, N) and pitch moment about the
// hinge (N·m) of the moth at the hover posture, whatever made them (the CFD trim,
// sim/cfd/cfd_trim.h, passes its cycle means here).
Eigen::Vector3d HoverTrimQuantities(const MothModel& model, const Eigen::Vector2d& force_s_N, double hinge_moment_Nm);

// Returns the trimmed model; the summary says whether it converged (a non-converged trim is a
// numerical outcome, not an exception).
MothModel Trim(const MothModel& model, const TrimOptions& options, TrimSummary* summary);

}  // namespace hoverlab
