// HYPRE's Struct PCG + PFMG (sim/cfd/hypre_poisson.h) against our multigrid: the same discrete
// problem, so the same solution to the tolerance, on a stretched walled box, a periodic box and
// inside a flow step. Its own test binary: HYPRE starts MPI (a singleton, no launcher), and
// OpenMPI's init-time allocations are suppressed under LeakSanitizer by library (.ci/lsan.supp),
// which matches only with the slow unwinder (see tests/app/sweep_mpi_test.cpp).
#include "sim/cfd/hypre_poisson.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/cfd/multigrid.h"
#include "sim/cfd/projection.h"

extern "C" const char* __asan_default_options() { return "fast_unwind_on_malloc=0"; }

namespace hoverlab::cfd {
namespace {

Grid Box(int n, bool periodic, double beta) {
  Grid g;
  for (int d = 0; d < 3; ++d) {
    AxisSpec spec{0, 1, n, periodic, {}};
    if (beta > 0) {
      spec.stretching.type = Stretching::Type::kTanh;
      spec.stretching.beta = beta;
    }
    g.axis[d] = Axis(spec, "axis");
  }
  return g;
}

Array3 RandomField(const Grid& g, unsigned seed) {
  Array3 a(g.n(0), g.n(1), g.n(2));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < g.n(2); ++k)
    for (int j = 0; j < g.n(1); ++j)
      for (int i = 0; i < g.n(0); ++i) a(i, j, k) = u(rng);
  return a;
}

double MaxDifference(const Array3& a, const Array3& b) {
  double d = 0;
  for (int k = 0; k < a.n(2); ++k)
    for (int j = 0; j < a.n(1); ++j)
      for (int i = 0; i < a.n(0); ++i) d = std::max(d, std::abs(a(i, j, k) - b(i, j, k)));
  return d;
}

// Both to max |rhs − Lφ| ≤ 1e-9; both means are zero, so φ_hypre − φ_mg = L⁻¹(r_mg − r_hypre) and
// |Δφ| ≤ ‖L⁻¹‖ 2e-9 with ‖L⁻¹‖ ≤ 1/λ_min < 1/π² on the unit box (the slowest Neumann or periodic
// mode): 2.1e-10, held to 3e-10.
void ExpectAgreement(const Grid& g) {
  PoissonOptions options;
  PoissonMultigrid mg(g, options);
  HyprePoisson hypre(g, options);
  Array3 rhs_mg = RandomField(g, 11), rhs_hypre = rhs_mg;
  Array3 phi_mg(g.n(0), g.n(1), g.n(2)), phi_hypre(g.n(0), g.n(1), g.n(2));
  const PoissonSummary a = mg.Solve(rhs_mg, &phi_mg, 1e-9);
  const PoissonSummary b = hypre.Solve(rhs_hypre, &phi_hypre, 1e-9);
  ASSERT_TRUE(a.converged);
  ASSERT_TRUE(b.converged) << b.cycles << " iterations, residual " << b.residual;
  EXPECT_GT(b.cycles, 0);
  EXPECT_LT(MaxDifference(phi_mg, phi_hypre), 3e-10);
  // HYPRE's own answer checked with our operator: the residual it reports is the true one.
  Array3 res;
  mg.Residual(rhs_hypre, phi_hypre, &res);
  double m = 0;
  for (double v : res.values()) m = std::max(m, std::abs(v));
  EXPECT_NEAR(m, b.residual, 1e-13);
}

TEST(HyprePoissonTest, AgreesWithMultigridOnAStretchedWalledBox) { ExpectAgreement(Box(32, false, 1.0)); }

TEST(HyprePoissonTest, AgreesWithMultigridOnAPeriodicBox) { ExpectAgreement(Box(32, true, 0.0)); }

// A channel with inflow, convective outflow and stretched cells, ten steps with each solver: the
// velocities agree to what the Poisson tolerance allows (dt · |∇Δφ| ≈ 1e-12 here), and both are
// divergence-free to the 1e-10 relative to the velocity scale.
TEST(HyprePoissonTest, FlowStepsAgreeWithMultigrid) {
  Grid g;
  AxisSpec x{0, 4, 32, false, {}}, y{-1, 1, 16, false, {}}, z{-1, 1, 16, false, {}};
  y.stretching.type = z.stretching.type = Stretching::Type::kTanh;
  y.stretching.beta = z.stretching.beta = 1.2;
  g.axis[0] = Axis(x, "x");
  g.axis[1] = Axis(y, "y");
  g.axis[2] = Axis(z, "z");
  Boundaries bc;
  bc.face[0].type = BoundaryType::kInflow;
  bc.face[0].velocity_m_s = Eigen::Vector3d(1, 0, 0);
  bc.face[1].type = BoundaryType::kOutflow;
  FlowState end[2];
  for (int m = 0; m < 2; ++m) {
    CfdOptions options;
    options.kinematic_viscosity_m2_s = 0.02;
    options.dt_s = 0.01;
    options.poisson.solver = m == 0 ? PoissonSolverType::kMultigrid : PoissonSolverType::kHypre;
    FlowSolver solver(g, bc, options);
    solver.Project();
    for (int s = 0; s < 10; ++s) {
      const StepStats stats = solver.Step();
      ASSERT_TRUE(stats.finite && stats.poisson_converged) << m;
      EXPECT_LT(stats.max_divergence, 1e-10) << m;
    }
    end[m] = solver.state();
  }
  for (int c = 0; c < 3; ++c) EXPECT_LT(MaxDifference(end[0].vel[c], end[1].vel[c]), 1e-10) << c;
}

}  // namespace
}  // namespace hoverlab::cfd
