// The controller fit (fitting/controller_fit.h) on a 20-wingbeat synthetic trial of the study's
// Case 1 at 1000 fps with 0.5° noise: one residual evaluation (double), one residual + Jacobian
// evaluation (automatic derivatives through the whole simulation), and a complete 4-parameter fit
// with its latency multi-start, tilt and offsets (the goal: at most 5 s on the 2-core
// machine). Run: build/tests/bench/fit_bench
#include <benchmark/benchmark.h>

#include "fitting/controller_fit.h"
#include "tests/fitting/synthetic_pitch.h"
#include "tests/flight/default_moth.h"

namespace hoverlab {
namespace {

ControllerFitOptions Options() { return testing::TiltFitOptions(); }
FitVector Start() { return testing::OffStart(); }

void BM_Residuals(benchmark::State& state, bool jacobian) {
  const ReducedModel model = testing::DefaultReducedModel();
  const MeasuredPitch measured = testing::SyntheticPitch(model, testing::CaseOneTruth(), 20, 0.5, 1);
  const PitchFitProblem problem(model, measured, Options());
  std::vector<double> r;
  Eigen::MatrixXd j;
  for (auto _ : state) {
    problem.Evaluate(testing::CaseOneTruth(), &r, jacobian ? &j : nullptr);
    benchmark::DoNotOptimize(r.data());
  }
  state.counters["residuals"] = problem.residual_count();
}

void BM_CompleteFit(benchmark::State& state) {
  const ReducedModel model = testing::DefaultReducedModel();
  const MeasuredPitch measured = testing::SyntheticPitch(model, testing::CaseOneTruth(), 20, 0.5, 1);
  ControllerFit fit;
  for (auto _ : state) {
    fit = FitController(model, measured, Start(), Options());
    benchmark::DoNotOptimize(fit.cost);
  }
  state.counters["polish_iterations"] = fit.iterations;
  state.counters["G_C_star"] = fit.estimate[kRateGainStar];
  state.counters["t_V_star"] = fit.estimate[kAngleLatencyStar];
}

BENCHMARK_CAPTURE(BM_Residuals, value, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Residuals, value_and_jacobian, true)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CompleteFit)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(3);

}  // namespace
}  // namespace hoverlab

BENCHMARK_MAIN();
