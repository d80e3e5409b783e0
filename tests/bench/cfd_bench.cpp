// Time per step of the flow solver on a periodic 3D Taylor–Green-like flow (u = sin x cos y cos z,
// v = −cos x sin y cos z, w = 0 in a 2π box, ν = 0.01 m²/s, CFL ≈ 0.3), split into advection–
// diffusion, Poisson and the rest (boundaries, divergence, correction, diagnostics), with the
// memory the solver holds per cell (resident-set growth from construction and one step). Then
// the sphere case (data/cases/sphere_re100.json: stretched grid, immersed body) the same way, and
// one Poisson solve by our multigrid and by HYPRE's Struct PCG + PFMG side by side (time per
// solve, iterations, and HYPRE's setup, paid again whenever the matrix changes).
#include <benchmark/benchmark.h>

#include <omp.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include <chrono>
#include <memory>
#include <random>

#include "sim/cfd/case_file.h"
#include "sim/cfd/ghost_cells.h"
#include "sim/cfd/initial_conditions.h"
#include "sim/cfd/multigrid.h"
#include "sim/cfd/projection.h"
#ifdef HOVERLAB_HAVE_HYPRE
#include "sim/cfd/hypre_poisson.h"
#endif

namespace {

using namespace hoverlab::cfd;

long ResidentBytes() {
  std::ifstream in("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  in >> pages_total >> pages_resident;
  return pages_resident * 4096;
}

void BM_TaylorGreenStep(benchmark::State& bench) {
  const int n = static_cast<int>(bench.range(0));
  const double two_pi = 2 * std::numbers::pi;
  Grid grid;
  for (int d = 0; d < 3; ++d) grid.axis[d] = Axis(AxisSpec{0, two_pi, n, true, {}}, "axis");
  Boundaries bc;
  for (auto& f : bc.face) f.type = BoundaryType::kPeriodic;
  CfdOptions options;
  options.kinematic_viscosity_m2_s = 0.01;
  options.dt_s = 0.3 * two_pi / n;
  const long before = ResidentBytes();
  FlowSolver solver(grid, bc, options);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i <= n; ++i) {
        const double x = grid.axis[0].face(i), y = grid.axis[1].center(j), z = grid.axis[2].center(k);
        solver.state().vel[0](i, j, k) = std::sin(x) * std::cos(y) * std::cos(z);
        const double xv = grid.axis[0].center(i % n), yv = grid.axis[1].face(j);
        solver.state().vel[1](i % n, j, k) = -std::cos(xv) * std::sin(yv) * std::cos(z);
      }
  solver.Step();  // warm-up: AB2 history, first-touch of every array
  const long bytes = ResidentBytes() - before;
  double advection = 0, poisson = 0, other = 0, cycles = 0;
  double steps = 0;
  for (auto _ : bench) {
    const StepStats s = solver.Step();
    advection += s.seconds_advection_diffusion;
    poisson += s.seconds_poisson;
    other += s.seconds_other;
    cycles += s.poisson_cycles;
    ++steps;
  }
  const double cells = static_cast<double>(grid.cells());
  const double total = advection + poisson + other;
  bench.counters["threads"] = omp_get_max_threads();
  bench.counters["ms_per_step"] = 1e3 * total / steps;
  bench.counters["ns_per_cell_step"] = 1e9 * total / steps / cells;
  bench.counters["advection_diffusion_ms"] = 1e3 * advection / steps;
  bench.counters["poisson_ms"] = 1e3 * poisson / steps;
  bench.counters["rest_ms"] = 1e3 * other / steps;
  bench.counters["poisson_cycles"] = cycles / steps;
  bench.counters["bytes_per_cell"] = static_cast<double>(bytes) / cells;
}

BENCHMARK(BM_TaylorGreenStep)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond)->Iterations(5);

// The sphere case after 40 steps from its impulsive start (the Poisson work of a settled flow).
void BM_SphereStep(benchmark::State& bench) {
  const CfdCase c = LoadCfdCase(std::string(HOVERLAB_DATA_DIR) + "/cases/sphere_re100.json");
  const Grid grid = c.MakeGrid();
  const long before = ResidentBytes();
  const GhostCells ghosts(grid, c.MakeBodies());
  FlowSolver solver(grid, c.boundaries, c.options);
  solver.SetGhostCells(&ghosts);
  SetInitialCondition(c, grid, &solver.state());
  solver.Project();
  for (int s = 0; s < 40; ++s) solver.Step();
  const long bytes = ResidentBytes() - before;
  double advection = 0, poisson = 0, other = 0, cycles = 0, steps = 0;
  for (auto _ : bench) {
    const StepStats s = solver.Step();
    advection += s.seconds_advection_diffusion;
    poisson += s.seconds_poisson;
    other += s.seconds_other;
    cycles += s.poisson_cycles;
    ++steps;
  }
  const double cells = static_cast<double>(grid.cells()), total = advection + poisson + other;
  bench.counters["cells"] = cells;
  bench.counters["ms_per_step"] = 1e3 * total / steps;
  bench.counters["ns_per_cell_step"] = 1e9 * total / steps / cells;
  bench.counters["advection_diffusion_ms"] = 1e3 * advection / steps;
  bench.counters["poisson_ms"] = 1e3 * poisson / steps;
  bench.counters["rest_ms"] = 1e3 * other / steps;
  bench.counters["poisson_cycles"] = cycles / steps;
  bench.counters["bytes_per_cell"] = static_cast<double>(bytes) / cells;
}

BENCHMARK(BM_SphereStep)->Unit(benchmark::kMillisecond)->Iterations(10);

// One solve from zero of a rough right-hand side on the periodic n³ box of BM_TaylorGreenStep, to
// max |rhs − Lφ| ≤ 1e-8 max |rhs|: solver 0 is our multigrid (flexible CG, V(2,2)), 1 is HYPRE.
void BM_PoissonSolve(benchmark::State& bench) {
  const int solver_index = static_cast<int>(bench.range(0)), n = static_cast<int>(bench.range(1));
  Grid grid;
  for (int d = 0; d < 3; ++d) grid.axis[d] = Axis(AxisSpec{0, 2 * std::numbers::pi, n, true, {}}, "axis");
  PoissonOptions options;
  std::unique_ptr<PoissonSolver> solver;
  const auto start = std::chrono::steady_clock::now();
  if (solver_index == 0) {
    solver = std::make_unique<PoissonMultigrid>(grid, options);
  } else {
#ifdef HOVERLAB_HAVE_HYPRE
    solver = std::make_unique<HyprePoisson>(grid, options);
#else
    bench.SkipWithError("HYPRE is not built in");
    return;
#endif
  }
  const double setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Array3 rhs0(n, n, n);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) rhs0(i, j, k) = u(rng);
  double seconds = 0, iterations = 0, solves = 0;
  bool converged = true;
  for (auto _ : bench) {
    Array3 rhs = rhs0, phi(n, n, n);
    const auto t0 = std::chrono::steady_clock::now();
    const PoissonSummary s = solver->Solve(rhs, &phi, 1e-8);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    iterations += s.cycles;
    converged = converged && s.converged;
    ++solves;
  }
  bench.SetLabel(std::string(solver->name()) + (converged ? "" : " (not converged)"));
  bench.counters["ms_per_solve"] = 1e3 * seconds / solves;
  bench.counters["iterations"] = iterations / solves;
  bench.counters["ms_per_iteration"] = 1e3 * seconds / iterations;
  bench.counters["setup_ms"] = 1e3 * setup_s;
}

BENCHMARK(BM_PoissonSolve)
    ->ArgsProduct({{0, 1}, {64, 128}})
    ->ArgNames({"hypre", "n"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
