// The 2D Taylor–Green vortex (exact solution in REFERENCES.md) in a thin periodic box: the
// velocity error at t = 1 s falls at least 3.6× per grid doubling over three grids (4× for a
// scheme second order in space and time, with dt ∝ h), on uniform and on stretched grids.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim/cfd/initial_conditions.h"
#include "sim/cfd/projection.h"

namespace hoverlab::cfd {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

struct Run {
  double error = 0;         // RMS of the velocity error over the faces, m/s
  double max_divergence = 0;  // relative, the largest over the steps
};

Run RunTaylorGreen(int n, double beta) {
  Grid grid;
  for (int d = 0; d < 2; ++d) {
    AxisSpec spec{0, kTwoPi, n, true, {}};
    if (beta > 0) {
      spec.stretching.type = Stretching::Type::kTanh;
      spec.stretching.beta = beta;
    }
    grid.axis[d] = Axis(spec, "axis");
  }
  grid.axis[2] = Axis(AxisSpec{0, kTwoPi / n, 1, true, {}}, "z");
  Boundaries bc;
  for (auto& f : bc.face) f.type = BoundaryType::kPeriodic;
  CfdOptions options;
  options.kinematic_viscosity_m2_s = 0.02;
  const int steps = 10 * n / 16;
  options.dt_s = 1.0 / steps;
  options.Check(grid);
  FlowSolver solver(grid, bc, options);
  const TaylorGreen tg{1.0, 1.0, options.kinematic_viscosity_m2_s};
  tg.Set(grid, 0, &solver.state());
  Run run;
  for (int s = 0; s < steps; ++s) {
    const StepStats stats = solver.Step();
    EXPECT_TRUE(stats.finite && stats.poisson_converged);
    run.max_divergence = std::max(run.max_divergence, stats.max_divergence);
  }
  FlowState exact = MakeFlowState(grid);
  tg.Set(grid, solver.time_s(), &exact);
  double sum = 0;
  long count = 0;
  for (int c = 0; c < 2; ++c)
    for (int j = 0; j < exact.vel[c].n(1); ++j)
      for (int i = 0; i < exact.vel[c].n(0); ++i) {
        const double e = solver.state().vel[c](i, j, 0) - exact.vel[c](i, j, 0);
        sum += e * e;
        ++count;
      }
  run.error = std::sqrt(sum / static_cast<double>(count));
  return run;
}

void ExpectSecondOrder(double beta) {
  const Run a = RunTaylorGreen(16, beta), b = RunTaylorGreen(32, beta), c = RunTaylorGreen(64, beta);
  std::printf("Taylor-Green (stretching beta %.1f): RMS errors %.3e %.3e %.3e m/s, ratios %.2f %.2f\n", beta, a.error,
              b.error, c.error, a.error / b.error, b.error / c.error);
  EXPECT_GT(a.error / b.error, 3.6) << a.error << " " << b.error;
  EXPECT_GT(b.error / c.error, 3.6) << b.error << " " << c.error;
  // The divergence bound, relative to the velocity scale (1 m/s).
  for (const Run& r : {a, b, c}) EXPECT_LT(r.max_divergence, 1e-10);
}

TEST(TaylorGreenTest, ErrorFallsFourfoldPerDoublingOnAUniformGrid) { ExpectSecondOrder(0); }

TEST(TaylorGreenTest, ErrorFallsFourfoldPerDoublingOnAStretchedGrid) { ExpectSecondOrder(0.8); }

}  // namespace
}  // namespace hoverlab::cfd
