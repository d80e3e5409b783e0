// Estimating the neurosensory controller (paper Eq. 15: G_C, G_V, t_C, t_V) and the perturbation
// from a trial's measured body pitch and stroke-plane angle, by output error: the reduced model
// (pitch_model.h) is simulated from the trial's start and its two series are matched to the
// measured ones in degrees,
//
//   minimise ½ Σ_i [w_b ρ(θ_b,model(t_i) − θ_b,i)]² + ½ Σ_j [w_s ρ(β_model(t_j) − β_j)]²,
//
// ρ the identity or a robust "square-root" loss, ρ(r)² = Huber or Cauchy of r² with a scale in
// degrees, so one outlying frame cannot pull the fit. Ceres differentiates the whole simulation
// automatically (latencies included, through the delay buffer's Hermite history).
//
// The cost is multimodal in the latencies: the fit first solves on a grid of (t_C*, t_V*) with the
// latencies held (everything else free), keeps the best few nodes, and polishes them with all
// parameters free. The grid also gives the profile of the cost along each latency (the minimum over
// the other latency's nodes, gains and perturbation optimised).
//
// Uncertainty: the covariance of the free parameters from ceres::Covariance (the Gauss–Newton
// (JᵀJ)⁻¹ at the optimum) scaled by the residual variance σ² = Σr²/(N − p) and inflated by
// (1 + ρ₁)/(1 − ρ₁), ρ₁ the lag-1 autocorrelation of the residuals (an AR(1) effective sample size:
// kinematics are smoothed and splined, so neighbouring frames are not independent). 95 % intervals
// are ±1.96 standard errors. The fit is reported unidentifiable when the covariance is
// rank-deficient, or when a controller parameter's interval is wider than the whole range of the
// study's maps (G_C* 0.29, G_V* 4.35, t_C* 1, t_V* 20): the data then say nothing about it; or
// when the trial's perturbation is not told from none (every free perturbation parameter's interval
// holds zero, and no fixed one is non-zero): a near-zero tilt then lets a fast controller grow an
// oscillation that follows the noise, and the covariance looks tight around gains the trial never
// exercised (a hover-only trial of 5 wingbeats was reported identified without this). An
// optional bootstrap over wingbeats (resampling whole wingbeats with replacement, each resample
// polished from the estimate) gives percentile intervals as a check on the linearised ones.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "fitting/measured_pitch.h"
#include "fitting/pitch_model.h"
#include "sim/flight/reduced_model.h"

namespace hoverlab {

enum class RobustLoss { kNone, kHuber, kCauchy };
// "none", "huber", "cauchy"; throws InputError naming NAME otherwise.
RobustLoss RobustLossFromName(const std::string& name);
std::string RobustLossName(RobustLoss loss);

struct ControllerFitOptions {
  std::array<bool, kFitParameterCount> free{};  // which parameters are estimated (the rest stay at the start)
  double body_weight = 1, stroke_weight = 1;    // per series, on residuals in degrees
  RobustLoss loss = RobustLoss::kHuber;
  double loss_scale_deg = 2;  // a few times the noise of good kinematics (0.5°), far below a tracking glitch
  int steps_per_wingbeat = 50;
  // The latency multi-start: nodes uniformly spaced on [0, max] (both ends included).
  int rate_latency_nodes = 6, angle_latency_nodes = 7;
  double rate_latency_max_star = 1, angle_latency_max_star = 3;
  int polish_starts = 3;
  int grid_iterations = 30, polish_iterations = 200;
  int bootstrap_samples = 0;
  unsigned bootstrap_seed = 1;
  // Called with the fraction done and the stage ("latency grid", "polish", "bootstrap"); from one
  // thread at a time.
  std::function<void(double fraction, const std::string& stage)> progress;
};

struct LatencyProfile {
  std::vector<double> latency_star;  // the grid nodes
  std::vector<double> cost;          // minimum cost over the other latency at each node
};

struct ControllerFit {
  FitVector estimate{};
  std::array<bool, kFitParameterCount> free{};
  FitVector standard_error{};  // NaN for fixed parameters or without a covariance
  FitVector ci95_low{}, ci95_high{};
  std::vector<int> free_indices;
  Eigen::MatrixXd correlation;  // over free_indices
  bool covariance_ok = false;
  bool identifiable = false;
  std::vector<std::string> warnings;
  double cost = 0;              // ½ Σ r² at the estimate
  int iterations = 0;           // of the polish that won
  std::string termination;      // Ceres' termination type of that polish
  std::string solver_message;
  int residuals = 0, body_samples = 0, stroke_samples = 0;
  double residual_sigma_deg = 0;  // sqrt(Σr²/(N − p))
  double autocorrelation = 0;     // lag-1, the larger of the two series
  double variance_inflation = 1;
  double body_rms_deg = 0, stroke_rms_deg = 0;  // of the plain residuals
  LatencyProfile rate_profile, angle_profile;
  Eigen::MatrixXd grid_cost;  // rate_latency_nodes × angle_latency_nodes (NaN: the start diverged)
  std::vector<double> fitted_body_rad, fitted_stroke_rad;  // at the measured times, offsets included
  int bootstrap_samples = 0;                                // resamples that converged
  FitVector bootstrap_low{}, bootstrap_high{};              // 2.5 and 97.5 percentiles (NaN without)
};

// The residual vector of the fit and its Jacobian, exposed for the automatic-against-finite-
// difference check and for diagnostics.
class PitchFitProblem {
 public:
  PitchFitProblem(const ReducedModel& model, const MeasuredPitch& measured, const ControllerFitOptions& options);
  int residual_count() const { return static_cast<int>(rows_.size()); }
  // Residuals (degrees, weighted and robustified) and, if JACOBIAN is not null, their derivatives
  // with respect to all kFitParameterCount parameters by automatic differentiation. Returns false
  // when the simulation leaves the model's range.
  bool Evaluate(const FitVector& p, std::vector<double>* residuals, Eigen::MatrixXd* jacobian) const;

 private:
  struct Row {
    int sample;
    bool stroke;  // else body pitch
  };
  const ReducedModel& model_;
  const MeasuredPitch& measured_;
  ControllerFitOptions options_;
  std::vector<Row> rows_;
};

// Throws InputError naming the kinematics file when the trial is too short for the latencies or has
// too few samples for the free parameters.
ControllerFit FitController(const ReducedModel& model, const MeasuredPitch& measured, const FitVector& start,
                            const ControllerFitOptions& options);

}  // namespace hoverlab
