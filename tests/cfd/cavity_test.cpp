// Lid-driven cavity at Re 100 and 1000 on 128 × 128 cells (a thin periodic slab, one cell deep)
// against Ghia, Ghia & Shin 1982 (data/reference/ghia1982.csv): the RMS deviation of the two
// centre-line profiles at their 15 interior points is at most 2 % of the lid speed (the issue's
// bound; a second-order scheme at this resolution is expected near 0.5–1.5 %).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/csv.h"
#include "sim/cfd/diagnostics.h"
#include "sim/cfd/projection.h"

namespace hoverlab::cfd {
namespace {

struct CavityResult {
  double rms_u = 0, rms_v = 0;  // in units of the lid speed
  double max_divergence = 0;
  double final_change = 0;  // max |Δu| over the last 1 s of flow time, m/s
};

// Linear interpolation of the cell-centred samples VALUES (positions CENTERS) with the wall value
// at 0 and the lid value at 1.
double Sample(const std::vector<double>& centers, const std::vector<double>& values, double lo, double hi, double x) {
  if (x <= centers.front()) return lo + (values.front() - lo) * x / centers.front();
  if (x >= centers.back()) return values.back() + (hi - values.back()) * (x - centers.back()) / (1 - centers.back());
  std::size_t i = 1;
  while (centers[i] < x) ++i;
  const double t = (x - centers[i - 1]) / (centers[i] - centers[i - 1]);
  return (1 - t) * values[i - 1] + t * values[i];
}

CavityResult RunCavity(int re, int n, double t_end_s, double dt_s) {
  Grid grid;
  grid.axis[0] = Axis(AxisSpec{0, 1, n, false, {}}, "x");
  grid.axis[1] = Axis(AxisSpec{0, 1, n, false, {}}, "y");
  grid.axis[2] = Axis(AxisSpec{0, 1.0 / n, 1, true, {}}, "z");
  Boundaries bc;
  bc.face[3].velocity_m_s = Eigen::Vector3d(1, 0, 0);  // the lid, y = 1
  bc.face[4].type = bc.face[5].type = BoundaryType::kPeriodic;
  CfdOptions options;
  options.kinematic_viscosity_m2_s = 1.0 / re;
  options.dt_s = dt_s;
  options.Check(grid);
  FlowSolver solver(grid, bc, options);
  CavityResult result;
  const long steps = std::lround(t_end_s / dt_s), last_second = std::lround(1.0 / dt_s);
  Array3 u_before;
  for (long s = 0; s < steps; ++s) {
    if (s == steps - last_second) u_before = solver.state().vel[0];
    const StepStats stats = solver.Step();
    EXPECT_TRUE(stats.finite && stats.poisson_converged) << "step " << s;
    result.max_divergence = std::max(result.max_divergence, stats.max_divergence);
  }
  for (std::size_t i = 0; i < u_before.values().size(); ++i)
    result.final_change = std::max(result.final_change, std::abs(solver.state().vel[0].values()[i] - u_before.values()[i]));

  const CsvTable ghia = ReadCsv(std::string(HOVERLAB_DATA_DIR) + "/reference/ghia1982.csv");
  const int col = re == 100 ? 1 : (re == 400 ? 2 : 3);
  std::vector<double> centers(n), u_line(n), v_line(n);
  for (int j = 0; j < n; ++j) {
    centers[j] = grid.axis[1].center(j);
    u_line[j] = solver.state().vel[0](n / 2, j, 0);  // the x-face at x = 0.5
    v_line[j] = solver.state().vel[1](j, n / 2, 0);  // the y-face at y = 0.5
  }
  double su = 0, sv = 0;
  int nu = 0, nv = 0;
  for (std::size_t r = 1; r + 1 < ghia.rows.size(); ++r) {
    const auto& row = ghia.rows[r];
    if (std::isfinite(row[col])) {
      const double e = Sample(centers, u_line, 0, 1, row[0]) - row[col];
      su += e * e, ++nu;
    }
    if (std::isfinite(row[4 + col])) {
      const double e = Sample(centers, v_line, 0, 0, row[4]) - row[4 + col];
      sv += e * e, ++nv;
    }
  }
  result.rms_u = std::sqrt(su / nu);
  result.rms_v = std::sqrt(sv / nv);
  std::printf("cavity Re %d, %d x %d: RMS deviation u %.4f, v %.4f (lid speed 1); max divergence %.2e; "
              "max |du| over the last second %.2e m/s\n",
              re, n, n, result.rms_u, result.rms_v, result.max_divergence, result.final_change);
  return result;
}

TEST(CavityTest, Re100MatchesGhiaWithin2PercentOfTheLidSpeed) {
  // dt: below the explicit-diffusion limit h²/(8ν) = 7.6e-4 s; by t = 12 s the flow is steady.
  const CavityResult r = RunCavity(100, 128, 12.0, 6e-4);
  EXPECT_LT(r.rms_u, 0.02);
  EXPECT_LT(r.rms_v, 0.02);
  EXPECT_LT(r.max_divergence, 1e-10);
  EXPECT_LT(r.final_change, 1e-3);  // steady: the comparison is with a steady solution
}

TEST(CavityTest, Re1000MatchesGhiaWithin2PercentOfTheLidSpeed) {
  // dt: convective CFL ≈ 0.3 at the lid (diffusion allows 7.6e-3 s); steady by t ≈ 50 s.
  const CavityResult r = RunCavity(1000, 128, 50.0, 2.5e-3);
  EXPECT_LT(r.rms_u, 0.02);
  EXPECT_LT(r.rms_v, 0.02);
  EXPECT_LT(r.max_divergence, 1e-10);
  EXPECT_LT(r.final_change, 1e-3);
}

}  // namespace
}  // namespace hoverlab::cfd
