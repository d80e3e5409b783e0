// Time per step of the flow solver on a periodic 3D Taylor–Green-like flow (u = sin x cos y cos z,
// v = −cos x sin y cos z, w = 0 in a 2π box, ν = 0.01 m²/s, CFL ≈ 0.3), split into advection–
// diffusion, Poisson and the rest (boundaries, divergence, correction, diagnostics), with the
// memory the solver holds per cell (resident-set growth from construction and one step).
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include "sim/cfd/initial_conditions.h"
#include "sim/cfd/projection.h"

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
  bench.counters["ms_per_step"] = 1e3 * total / steps;
  bench.counters["ns_per_cell_step"] = 1e9 * total / steps / cells;
  bench.counters["advection_diffusion_ms"] = 1e3 * advection / steps;
  bench.counters["poisson_ms"] = 1e3 * poisson / steps;
  bench.counters["rest_ms"] = 1e3 * other / steps;
  bench.counters["poisson_cycles"] = cycles / steps;
  bench.counters["bytes_per_cell"] = static_cast<double>(bytes) / cells;
}

BENCHMARK(BM_TaylorGreenStep)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
