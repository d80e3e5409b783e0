#include "fitting/controller_fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <random>

#include "core/input_error.h"
#include "core/constants.h"

namespace hoverlab {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The study's map ranges (MODEL.md, Figs. 9 and 13): an interval wider than this says nothing.
constexpr std::array<double, 4> kIdentifiableWidth{0.29, 4.35, 1.0, 20.0};
constexpr double kCorrelationWarning = 0.95;

// ρ(r) with ρ(r)² = Huber(r²) or Cauchy(r²) (scale δ): the robust cost as a plain sum of squares,
// so that one residual block can carry the whole series.
template <typename T>
T Robust(const T& r, RobustLoss loss, double delta) {
  using std::log;
  using std::sqrt;
  const double value = ValueOf(r), sign = value < 0 ? -1.0 : 1.0;
  switch (loss) {
    case RobustLoss::kNone:
      return r;
    case RobustLoss::kHuber:
      if (std::abs(value) <= delta) return r;
      return sign * sqrt(2.0 * delta * (sign * r) - delta * delta);
    case RobustLoss::kCauchy:
      if (std::abs(value) < 1e-8 * delta) return r;  // ρ(r) = r + O(r³) there; sqrt would not differentiate at 0
      return sign * delta * sqrt(log(1.0 + (r * r) / (delta * delta)));
  }
  return r;
}

struct ResidualRow {
  int sample;
  bool stroke;
  double weight;  // series weight × sqrt(bootstrap multiplicity)
};

struct PitchResiduals {
  const ReducedModel* model;
  const MeasuredPitch* measured;
  std::vector<ResidualRow> rows;
  RobustLoss loss;
  double loss_scale_deg;
  int steps_per_wingbeat;

  template <typename T>
  bool operator()(const T* p, T* residuals) const {
    const std::size_t n = measured->time_s.size();
    std::vector<T> body(n), stroke(n);
    if (!SimulatePitch(*model, p, steps_per_wingbeat, measured->time_s, body.data(), stroke.data())) return false;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const ResidualRow& row = rows[k];
      const T difference_deg = row.stroke ? (stroke[row.sample] - measured->stroke_plane_rad[row.sample]) * kDegPerRad
                                          : (body[row.sample] - measured->body_pitch_rad[row.sample]) * kDegPerRad;
      residuals[k] = row.weight * Robust(difference_deg, loss, loss_scale_deg);
    }
    return true;
  }
};

// The residuals as a function of the free parameters FREE only (the others held at BASE), so that
// the automatic derivatives carry as many partials as there are free parameters, not
// kFitParameterCount. One block of free.size() parameters.
struct FreeResiduals {
  PitchResiduals residuals;
  FitVector base;
  std::vector<int> free;

  template <typename T>
  bool operator()(const T* const* x, T* out) const {
    std::array<T, kFitParameterCount> p;
    for (int k = 0; k < kFitParameterCount; ++k) p[k] = T(base[k]);
    for (std::size_t a = 0; a < free.size(); ++a) p[free[a]] = x[0][a];
    return residuals(p.data(), out);
  }
};

// Each Jet width is one more instantiation of the whole templated flight model, so the derivatives
// come in three widths rather than one per free count: the narrowest of kJetWidths that holds them
// all, in one pass, the unused partials zero. With a width per count this file took 39 s to compile
// at -O3 and 84 s under the sanitizers, with these three 12 s and 26 s; the fits run ≈ 4 % slower
// (tests/fitting), one width of 12 ≈ 18 % slower.
constexpr std::array<int, 3> kJetWidths{4, 8, kFitParameterCount};
static_assert(kJetWidths.back() == kFitParameterCount);

template <int Width>
ceres::CostFunction* MakeCostOfWidth(const PitchResiduals& residuals, const FitVector& base,
                                     const std::vector<int>& free) {
  auto* cost = new ceres::DynamicAutoDiffCostFunction<FreeResiduals, Width>(new FreeResiduals{residuals, base, free});
  cost->AddParameterBlock(static_cast<int>(free.size()));
  cost->SetNumResiduals(static_cast<int>(residuals.rows.size()));
  return cost;
}

// The cost function of the parameters listed in FREE (1 to kFitParameterCount of them).
ceres::CostFunction* MakeCost(const PitchResiduals& residuals, const FitVector& base, const std::vector<int>& free) {
  const int n = static_cast<int>(free.size());
  if (n <= kJetWidths[0]) return MakeCostOfWidth<kJetWidths[0]>(residuals, base, free);
  if (n <= kJetWidths[1]) return MakeCostOfWidth<kJetWidths[1]>(residuals, base, free);
  return MakeCostOfWidth<kJetWidths[2]>(residuals, base, free);
}

std::vector<int> FreeIndices(const std::array<bool, kFitParameterCount>& free) {
  std::vector<int> indices;
  for (int k = 0; k < kFitParameterCount; ++k) {
    if (free[k]) indices.push_back(k);
  }
  return indices;
}

std::vector<ResidualRow> RowsOf(const MeasuredPitch& measured, const ControllerFitOptions& options) {
  std::vector<ResidualRow> rows;
  for (std::size_t i = 0; i < measured.time_s.size(); ++i) {
    if (std::isfinite(measured.body_pitch_rad[i])) rows.push_back({static_cast<int>(i), false, options.body_weight});
  }
  for (std::size_t i = 0; i < measured.time_s.size(); ++i) {
    if (std::isfinite(measured.stroke_plane_rad[i])) rows.push_back({static_cast<int>(i), true, options.stroke_weight});
  }
  return rows;
}

struct Solution {
  FitVector p{};
  double cost = kNaN;
  int iterations = 0;
  std::string termination, message;
  bool usable = false;
};

}  // namespace

RobustLoss RobustLossFromName(const std::string& name) {
  if (name == "none") return RobustLoss::kNone;
  if (name == "huber") return RobustLoss::kHuber;
  if (name == "cauchy") return RobustLoss::kCauchy;
  throw InputError("loss '" + name + "' is not one of none, huber, cauchy");
}

std::string RobustLossName(RobustLoss loss) {
  switch (loss) {
    case RobustLoss::kNone:
      return "none";
    case RobustLoss::kHuber:
      return "huber";
    case RobustLoss::kCauchy:
      return "cauchy";
  }
  return "none";
}

PitchFitProblem::PitchFitProblem(const ReducedModel& model, const MeasuredPitch& measured,
                                 const ControllerFitOptions& options)
    : model_(model), measured_(measured), options_(options) {
  for (const ResidualRow& row : RowsOf(measured, options)) rows_.push_back({row.sample, row.stroke});
}

bool PitchFitProblem::Evaluate(const FitVector& p, std::vector<double>* residuals, Eigen::MatrixXd* jacobian) const {
  const PitchResiduals functor{&model_, &measured_, RowsOf(measured_, options_), options_.loss,
                               options_.loss_scale_deg, options_.steps_per_wingbeat};
  std::array<bool, kFitParameterCount> all;
  all.fill(true);
  const std::unique_ptr<ceres::CostFunction> cost(MakeCost(functor, p, FreeIndices(all)));
  const int n = residual_count();
  residuals->assign(n, 0.0);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows(n, kFitParameterCount);
  const double* parameters[] = {p.data()};
  double* jacobians[] = {rows.data()};
  const bool ok = cost->Evaluate(parameters, residuals->data(), jacobian ? jacobians : nullptr);
  if (ok && jacobian) *jacobian = rows;
  return ok;
}

namespace {

class ControllerFitter {
 public:
  ControllerFitter(const ReducedModel& model, const MeasuredPitch& measured, const ControllerFitOptions& options)
      : model_(model), measured_(measured), options_(options), rows_(RowsOf(measured, options)) {
    bounds_low_.fill(0);
    bounds_high_.fill(0);
    for (int k = 0; k < kFitParameterCount; ++k) {
      bounds_low_[k] = FitParameters()[k].lower;
      bounds_high_[k] = FitParameters()[k].upper;
    }
    bounds_high_[kPulseOnsetWingbeats] = std::max(0.0, measured.duration_s() / model.period_s);
  }

  // Solves from START with the parameters marked in FREE free; MULTIPLICITY (per row, or empty)
  // weights rows for a bootstrap resample.
  Solution Solve(const FitVector& start, const std::array<bool, kFitParameterCount>& free, int iterations,
                 const std::vector<double>& multiplicity = {}) const {
    Solution solution;
    solution.p = start;
    for (int k = 0; k < kFitParameterCount; ++k) {
      solution.p[k] = std::clamp(solution.p[k], bounds_low_[k], bounds_high_[k]);
    }
    std::vector<double> residuals;
    if (!Residuals(solution.p, &residuals)) return solution;  // diverges from the start: not a start
    const std::vector<int> indices = FreeIndices(free);
    std::vector<double> x;
    for (int k : indices) x.push_back(solution.p[k]);
    ceres::Problem problem;
    AddBlock(&problem, solution.p, indices, x.data(), multiplicity);
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::DENSE_QR;
    solver.max_num_iterations = iterations;
    solver.function_tolerance = 1e-12;
    solver.gradient_tolerance = 1e-14;
    solver.parameter_tolerance = 1e-12;
    solver.num_threads = 1;  // the starts run in parallel instead
    solver.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);
    solution.cost = summary.final_cost;
    solution.iterations = static_cast<int>(summary.iterations.size()) - 1;
    solution.termination = ceres::TerminationTypeToString(summary.termination_type);
    solution.message = summary.message;
    solution.usable = summary.IsSolutionUsable() && std::isfinite(summary.final_cost);
    for (std::size_t a = 0; a < indices.size(); ++a) solution.p[indices[a]] = x[a];
    return solution;
  }

  // Residual-variance-scaled covariance of the free parameters at P (see the header); false when
  // ceres::Covariance finds the Jacobian rank-deficient.
  bool Covariance(const FitVector& p, const std::array<bool, kFitParameterCount>& free, Eigen::MatrixXd* covariance) const {
    const std::vector<int> indices = FreeIndices(free);
    std::vector<double> x;
    for (int k : indices) x.push_back(p[k]);
    ceres::Problem problem;
    AddBlock(&problem, p, indices, x.data(), {});
    ceres::Covariance::Options options;
    options.algorithm_type = ceres::DENSE_SVD;
    options.min_reciprocal_condition_number = 1e-14;
    options.null_space_rank = 0;
    options.num_threads = 1;
    ceres::Covariance estimator(options);
    const std::vector<std::pair<const double*, const double*>> blocks{{x.data(), x.data()}};
    if (!estimator.Compute(blocks, &problem)) return false;
    const int n = static_cast<int>(indices.size());
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> block(n, n);
    if (!estimator.GetCovarianceBlock(x.data(), x.data(), block.data())) return false;
    *covariance = block;
    return covariance->allFinite();
  }

  bool Residuals(const FitVector& p, std::vector<double>* residuals) const {
    PitchResiduals functor = Functor({});
    residuals->resize(rows_.size());
    return functor(p.data(), residuals->data());
  }

  const std::vector<ResidualRow>& rows() const { return rows_; }

 private:
  PitchResiduals Functor(const std::vector<double>& multiplicity) const {
    PitchResiduals functor{&model_, &measured_, rows_, options_.loss, options_.loss_scale_deg,
                           options_.steps_per_wingbeat};
    for (std::size_t k = 0; k < multiplicity.size(); ++k) functor.rows[k].weight *= std::sqrt(multiplicity[k]);
    return functor;
  }

  // The free parameters INDICES as the block X, the others held at BASE.
  void AddBlock(ceres::Problem* problem, const FitVector& base, const std::vector<int>& indices, double* x,
                const std::vector<double>& multiplicity) const {
    problem->AddResidualBlock(MakeCost(Functor(multiplicity), base, indices), nullptr, x);
    for (std::size_t a = 0; a < indices.size(); ++a) {
      problem->SetParameterLowerBound(x, static_cast<int>(a), bounds_low_[indices[a]]);
      problem->SetParameterUpperBound(x, static_cast<int>(a), bounds_high_[indices[a]]);
    }
  }

  const ReducedModel& model_;
  const MeasuredPitch& measured_;
  ControllerFitOptions options_;
  std::vector<ResidualRow> rows_;
  FitVector bounds_low_, bounds_high_;
};

std::vector<double> Nodes(int count, double max) {
  std::vector<double> nodes(std::max(count, 1), 0.0);
  for (int k = 0; k < count; ++k) nodes[k] = count == 1 ? 0.0 : max * k / (count - 1);
  return nodes;
}

// Lag-1 autocorrelation of the plain residuals of one series, over neighbouring samples.
double LagOneAutocorrelation(const std::vector<double>& fitted, const std::vector<double>& measured) {
  std::vector<double> r(fitted.size());
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    r[i] = fitted[i] - measured[i];
    if (std::isfinite(r[i])) sum += r[i], ++n;
  }
  if (n < 3) return 0;
  const double mean = sum / n;
  double c0 = 0, c1 = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!std::isfinite(r[i])) continue;
    c0 += (r[i] - mean) * (r[i] - mean);
    if (i + 1 < r.size() && std::isfinite(r[i + 1])) c1 += (r[i] - mean) * (r[i + 1] - mean);
  }
  return c0 > 0 ? c1 / c0 : 0;
}

double Rms(const std::vector<double>& fitted, const std::vector<double>& measured) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < fitted.size(); ++i) {
    const double r = fitted[i] - measured[i];
    if (std::isfinite(r)) sum += r * r, ++n;
  }
  return n ? std::sqrt(sum / n) * kDegPerRad : kNaN;
}

double Percentile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double at = q * static_cast<double>(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (at - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

}  // namespace

ControllerFit FitController(const ReducedModel& model, const MeasuredPitch& measured, const FitVector& start,
                            const ControllerFitOptions& options) {
  if (model.periodic_aero) {
    throw InputError("controller fit: the model has the periodic quasi-steady aerodynamics, which are double "
                     "precision only; the fit differentiates the linearised model");
  }
  const double duration_wingbeats = measured.duration_s() / model.period_s;
  const double longest_latency = std::max(start[kRateLatencyStar], start[kAngleLatencyStar]);
  if (!(duration_wingbeats > longest_latency)) {
    throw InputError::In(measured.path, "the trial lasts " + std::to_string(duration_wingbeats) +
                                            " wingbeats, not longer than the latency it starts from (" +
                                            std::to_string(longest_latency) +
                                            " wingbeats): the delayed feedback would never act, so neither "
                                            "latency can be estimated");
  }
  ControllerFitter fitter(model, measured, options);
  int free_count = 0;
  for (bool f : options.free) free_count += f ? 1 : 0;
  if (free_count == 0) throw InputError("controller fit: no parameter is free");
  const int n = static_cast<int>(fitter.rows().size());
  if (n <= 2 * free_count) {
    throw InputError::In(measured.path, "only " + std::to_string(n) + " finite samples for " +
                                            std::to_string(free_count) + " free parameters");
  }
  ControllerFit fit;
  fit.free = options.free;

  // 1. The latency grid (latencies held, the rest free), for the starts and the profiles.
  const bool rate_free = options.free[kRateLatencyStar], angle_free = options.free[kAngleLatencyStar];
  const std::vector<double> rate_nodes =
      rate_free ? Nodes(options.rate_latency_nodes, std::min(options.rate_latency_max_star, 0.5 * duration_wingbeats))
                : std::vector<double>{start[kRateLatencyStar]};
  const std::vector<double> angle_nodes =
      angle_free ? Nodes(options.angle_latency_nodes, std::min(options.angle_latency_max_star, 0.5 * duration_wingbeats))
                 : std::vector<double>{start[kAngleLatencyStar]};
  const int grid = static_cast<int>(rate_nodes.size() * angle_nodes.size());
  std::vector<Solution> starts(grid);
  const int bootstrap = std::max(0, options.bootstrap_samples);
  const int polish = std::min(std::max(1, options.polish_starts), grid);
  const double work = grid + polish * 4.0 + bootstrap * 4.0;  // a polish costs about four grid solves
  std::atomic<int> done{0};
  const auto report = [&](double amount, const char* stage) {
    const int now = done.fetch_add(static_cast<int>(amount)) + static_cast<int>(amount);
    if (!options.progress) return;
#pragma omp critical(hoverlab_fit_progress)
    options.progress(std::min(1.0, now / work), stage);
  };
  std::array<bool, kFitParameterCount> held = options.free;
  held[kRateLatencyStar] = held[kAngleLatencyStar] = false;
  const bool any_held_free = std::any_of(held.begin(), held.end(), [](bool f) { return f; });
#pragma omp parallel for schedule(dynamic)
  for (int node = 0; node < grid; ++node) {
    FitVector p = start;
    p[kRateLatencyStar] = rate_nodes[node / angle_nodes.size()];
    p[kAngleLatencyStar] = angle_nodes[node % angle_nodes.size()];
    if (any_held_free) {
      starts[node] = fitter.Solve(p, held, options.grid_iterations);
    } else {
      std::vector<double> r;
      starts[node].p = p;
      starts[node].usable = fitter.Residuals(p, &r);
      starts[node].cost = starts[node].usable ? 0.5 * std::inner_product(r.begin(), r.end(), r.begin(), 0.0) : kNaN;
    }
    report(1, "latency grid");
  }
  fit.grid_cost = Eigen::MatrixXd::Constant(rate_nodes.size(), angle_nodes.size(), kNaN);
  for (int node = 0; node < grid; ++node) {
    if (starts[node].usable) fit.grid_cost(node / angle_nodes.size(), node % angle_nodes.size()) = starts[node].cost;
  }
  const auto profile = [&](const std::vector<double>& nodes, bool rows) {
    LatencyProfile out;
    out.latency_star = nodes;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      double best = kNaN;
      const Eigen::VectorXd line = rows ? Eigen::VectorXd(fit.grid_cost.row(k)) : Eigen::VectorXd(fit.grid_cost.col(k));
      for (double c : line) {
        if (std::isfinite(c) && !(c >= best)) best = c;
      }
      out.cost.push_back(best);
    }
    return out;
  };
  if (rate_free) fit.rate_profile = profile(rate_nodes, true);
  if (angle_free) fit.angle_profile = profile(angle_nodes, false);

  // 2. Polish the best starts with everything free.
  std::vector<int> order;
  for (int node = 0; node < grid; ++node) {
    if (starts[node].usable) order.push_back(node);
  }
  if (order.empty()) {
    throw InputError::In(measured.path, "the model diverges from every start of the latency grid; check the "
                                        "scenario's perturbation and gains against the trial");
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) { return starts[a].cost < starts[b].cost; });
  order.resize(std::min<std::size_t>(order.size(), polish));
  std::vector<Solution> polished(order.size());
#pragma omp parallel for schedule(dynamic)
  for (int k = 0; k < static_cast<int>(order.size()); ++k) {
    polished[k] = fitter.Solve(starts[order[k]].p, options.free, options.polish_iterations);
    report(4, "polish");
  }
  const Solution* best = nullptr;
  for (const Solution& s : polished) {
    if (s.usable && (!best || s.cost < best->cost)) best = &s;
  }
  if (!best) throw InputError::In(measured.path, "no start converged: " + polished.front().message);
  fit.estimate = best->p;
  fit.cost = best->cost;
  fit.iterations = best->iterations;
  fit.termination = best->termination;
  fit.solver_message = best->message;

  // 3. Residuals, covariance, intervals, identifiability.
  const std::size_t samples = measured.time_s.size();
  fit.fitted_body_rad.assign(samples, kNaN);
  fit.fitted_stroke_rad.assign(samples, kNaN);
  SimulatePitch(model, fit.estimate.data(), options.steps_per_wingbeat, measured.time_s, fit.fitted_body_rad.data(),
                fit.fitted_stroke_rad.data());
  fit.body_samples = measured.finite_body();
  fit.stroke_samples = measured.finite_stroke();
  fit.residuals = n;
  fit.body_rms_deg = Rms(fit.fitted_body_rad, measured.body_pitch_rad);
  fit.stroke_rms_deg = Rms(fit.fitted_stroke_rad, measured.stroke_plane_rad);
  fit.residual_sigma_deg = std::sqrt(2 * fit.cost / (n - free_count));
  fit.autocorrelation = std::max(LagOneAutocorrelation(fit.fitted_body_rad, measured.body_pitch_rad),
                                 LagOneAutocorrelation(fit.fitted_stroke_rad, measured.stroke_plane_rad));
  const double rho = std::clamp(fit.autocorrelation, 0.0, 0.99);
  fit.variance_inflation = (1 + rho) / (1 - rho);
  for (int k = 0; k < kFitParameterCount; ++k) {
    if (options.free[k]) fit.free_indices.push_back(k);
  }
  fit.standard_error.fill(kNaN);
  fit.ci95_low.fill(kNaN);
  fit.ci95_high.fill(kNaN);
  fit.bootstrap_low.fill(kNaN);
  fit.bootstrap_high.fill(kNaN);
  Eigen::MatrixXd covariance;
  fit.covariance_ok = fitter.Covariance(fit.estimate, options.free, &covariance);
  fit.identifiable = fit.covariance_ok;
  if (!fit.covariance_ok) {
    fit.warnings.push_back(
        "the covariance is rank-deficient: some combination of the free parameters does not change the modelled "
        "pitch at all (a trial without a perturbation, or a parameter the data cannot see); no intervals");
  } else {
    covariance *= fit.residual_sigma_deg * fit.residual_sigma_deg * fit.variance_inflation;
    const int m = static_cast<int>(fit.free_indices.size());
    fit.correlation.resize(m, m);
    for (int a = 0; a < m; ++a) {
      for (int b = 0; b < m; ++b) {
        fit.correlation(a, b) = covariance(a, b) / std::sqrt(covariance(a, a) * covariance(b, b));
      }
    }
    for (int a = 0; a < m; ++a) {
      const int k = fit.free_indices[a];
      fit.standard_error[k] = std::sqrt(covariance(a, a));
      fit.ci95_low[k] = fit.estimate[k] - 1.96 * fit.standard_error[k];
      fit.ci95_high[k] = fit.estimate[k] + 1.96 * fit.standard_error[k];
      if (k <= kAngleLatencyStar && 2 * 1.96 * fit.standard_error[k] > kIdentifiableWidth[k]) {
        fit.identifiable = false;
        fit.warnings.push_back(std::string(FitParameters()[k].key) + " is not identified: its 95 % interval is " +
                               std::to_string(2 * 1.96 * fit.standard_error[k]) +
                               " wide, more than the study's whole map (" + std::to_string(kIdentifiableWidth[k]) +
                               ")");
      }
      for (int b = 0; b < a; ++b) {
        if (std::abs(fit.correlation(a, b)) > kCorrelationWarning) {
          fit.warnings.push_back(std::string(FitParameters()[fit.free_indices[b]].key) + " and " +
                                 FitParameters()[k].key + " correlate at " + std::to_string(fit.correlation(a, b)) +
                                 ": the data constrain a combination of them better than each");
        }
      }
    }
  }

  // A perturbation the trial cannot tell from none: the controller never acted on anything the
  // data show, whatever the covariance of its parameters says.
  if (fit.covariance_ok) {
    bool perturbed = false;
    for (int k : {kInitialTiltDeg, kPulseMomentStar, kPulseForceXStar, kPulseForceZStar}) {
      perturbed = perturbed || (options.free[k] ? std::abs(fit.estimate[k]) > 1.96 * fit.standard_error[k]
                                                : fit.estimate[k] != 0);
    }
    if (!perturbed) {
      fit.identifiable = false;
      fit.warnings.push_back(
          "the trial's perturbation is not told from none (the 95 % intervals of the free initial tilt and "
          "pulse hold zero): the controller's parameters then fit the noise; no controller is identified");
    }
  }

  // 4. Bootstrap over wingbeats.
  if (bootstrap > 0) {
    const int wingbeats = static_cast<int>(std::floor(duration_wingbeats)) + 1;
    std::vector<int> wingbeat_of_row;
    for (const ResidualRow& row : fitter.rows()) {
      wingbeat_of_row.push_back(
          std::min(wingbeats - 1, static_cast<int>(std::floor(measured.time_s[row.sample] / model.period_s))));
    }
    std::vector<FitVector> resampled(bootstrap);
    std::vector<char> converged(bootstrap, 0);
#pragma omp parallel for schedule(dynamic)
    for (int b = 0; b < bootstrap; ++b) {
      std::mt19937 random(options.bootstrap_seed + 7919u * static_cast<unsigned>(b));
      std::uniform_int_distribution<int> pick(0, wingbeats - 1);
      std::vector<double> count(wingbeats, 0.0);
      for (int k = 0; k < wingbeats; ++k) count[pick(random)] += 1;
      std::vector<double> multiplicity;
      for (int w : wingbeat_of_row) multiplicity.push_back(count[w]);
      const Solution s = fitter.Solve(fit.estimate, options.free, options.polish_iterations, multiplicity);
      resampled[b] = s.p;
      converged[b] = s.usable ? 1 : 0;
      report(4, "bootstrap");
    }
    for (int k : fit.free_indices) {
      std::vector<double> values;
      for (int b = 0; b < bootstrap; ++b) {
        if (converged[b]) values.push_back(resampled[b][k]);
      }
      fit.bootstrap_samples = static_cast<int>(values.size());
      if (values.size() >= 2) {
        fit.bootstrap_low[k] = Percentile(values, 0.025);
        fit.bootstrap_high[k] = Percentile(values, 0.975);
      }
    }
  }
  if (options.progress) options.progress(1.0, "done");
  return fit;
}

}  // namespace hoverlab
