#include "sim/cfd/multigrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hoverlab::cfd {
namespace {

constexpr double kPi = std::numbers::pi;

Grid StretchedBox(int n, bool periodic, double beta = 1.0) {
  Grid g;
  for (int d = 0; d < 3; ++d) {
    AxisSpec spec{0, 1, n, periodic, {}};
    spec.stretching.type = Stretching::Type::kTanh;
    spec.stretching.beta = beta;
    if (beta == 0) spec.stretching.type = Stretching::Type::kUniform;
    g.axis[d] = Axis(spec, "axis");
  }
  return g;
}

// φ = cos πx cos πy cos πz has zero normal gradient on the walls of [0,1]³ (and cos 2π·
// is periodic): a manufactured solution with ∇²φ = −3 (mπ)² φ.
struct Result {
  double error = 0;
  PoissonSummary summary;
};
Result SolveManufactured(int n, bool periodic, double beta = 1.0) {
  const Grid g = StretchedBox(n, periodic, beta);
  const double m = periodic ? 2 * kPi : kPi;
  Array3 rhs(n, n, n), phi(n, n, n), exact(n, n, n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double f = std::cos(m * g.axis[0].center(i)) * std::cos(m * g.axis[1].center(j)) *
                         std::cos(m * g.axis[2].center(k));
        exact(i, j, k) = f;
        rhs(i, j, k) = -3 * m * m * f;
      }
  PoissonMultigrid mg(g);
  Result r;
  r.summary = mg.Solve(rhs, &phi, 1e-10);
  // Compare after removing the mean of the exact field (φ is defined up to a constant).
  double mean = 0, vol = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double v = g.axis[0].width(i) * g.axis[1].width(j) * g.axis[2].width(k);
        mean += v * exact(i, j, k);
        vol += v;
      }
  mean /= vol;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) r.error = std::max(r.error, std::abs(phi(i, j, k) - exact(i, j, k) + mean));
  return r;
}

TEST(MultigridTest, CoarsensEveryAxisToTwoCells) {
  PoissonMultigrid mg(StretchedBox(32, false));
  ASSERT_EQ(mg.levels(), 5);  // 32, 16, 8, 4, 2
  EXPECT_EQ(mg.level_cells(4, 0), 2);
}

double RatePerCycle(const PoissonSummary& s) { return std::pow(s.residual / s.initial_residual, 1.0 / s.cycles); }

// Second order on a stretched grid: the error falls ≥ 3.6× per doubling (4× asymptotically).
// Point red-black smoothing loses speed where cells are anisotropic (up to 2.4:1 here at β = 1),
// so the cycle rate is held to 0.35 there and to 0.125 on a uniform grid, where V(2,2) with these
// transfers measures 0.10 (Trottenberg et al. 2001 give ≈ 0.1 for this cycle).
TEST(MultigridTest, NeumannSolutionConvergesAtSecondOrder) {
  const Result a = SolveManufactured(16, false), b = SolveManufactured(32, false);
  ASSERT_TRUE(a.summary.converged && b.summary.converged);
  EXPECT_GT(a.error / b.error, 3.6) << a.error << " " << b.error;
  EXPECT_LT(RatePerCycle(b.summary), 0.35) << b.summary.cycles << " cycles";
  const Result u = SolveManufactured(32, false, 0);
  EXPECT_LT(RatePerCycle(u.summary), 0.125) << u.summary.cycles << " cycles";
}

TEST(MultigridTest, PeriodicSolutionConvergesAtSecondOrder) {
  const Result a = SolveManufactured(16, true), b = SolveManufactured(32, true);
  ASSERT_TRUE(a.summary.converged && b.summary.converged);
  EXPECT_GT(a.error / b.error, 3.6) << a.error << " " << b.error;
  EXPECT_LT(RatePerCycle(b.summary), 0.35) << b.summary.cycles << " cycles";
  const Result u = SolveManufactured(32, true, 0);
  EXPECT_LT(RatePerCycle(u.summary), 0.125) << u.summary.cycles << " cycles";
}

}  // namespace
}  // namespace hoverlab::cfd
