// Wall time per wingbeat of the fixed-body hover case (data/cases/moth_hover_fixed.json): the
// moth's three moving parts re-placed every step, the flow step, and the surface loads, timed per
// step after a warm-up and multiplied by the steps of one wingbeat. Arg 64: the case as shipped
// (64³, its own steps per wingbeat). Arg 128: every axis (and its fine band) at twice the cells,
// at the study's 700 steps per wingbeat. The warm-up (kWarmUpSteps) takes the flow past its
// first steps from rest, whose Poisson solves are not those of the run (128³ at the case's former
// tolerance 1e-7: 9 iterations per step over the first 16 steps, 6–7 from step 17 to 40); counters give the split per step and
// the Poisson iterations (flexible-CG iterations, one V-cycle each) per step.
#include <benchmark/benchmark.h>

#include <chrono>

#include "sim/cfd/case_file.h"
#include "sim/cfd/moth_flow.h"

namespace {

using namespace hoverlab;
using namespace hoverlab::cfd;

constexpr int kWarmUpSteps = 20;

void BM_MothHoverFixedBody(benchmark::State& bench) {
  const int n = static_cast<int>(bench.range(0));
  CfdCase c = LoadCfdCase(std::string(HOVERLAB_DATA_DIR) + "/cases/moth_hover_fixed.json");
  const MothModel model = LoadMothModel(c.moth->model_path);
  double steps_per_wingbeat = model.period_s / c.options.dt_s;
  if (n != c.axes[0].cells) {
    const double factor = static_cast<double>(n) / c.axes[0].cells;
    for (AxisSpec& a : c.axes) {
      a.cells = static_cast<int>(a.cells * factor);
      a.stretching.fine_cells = static_cast<int>(a.stretching.fine_cells * factor);
    }
    steps_per_wingbeat = 700;  // the study's time step at 128³
    c.options.dt_s = model.period_s / steps_per_wingbeat;
  }
  const Grid grid = c.MakeGrid();
  MothFlow flow(grid, c.boundaries, c.options, model, *c.moth);
  flow.Start();
  for (int s = 0; s < kWarmUpSteps; ++s) flow.Step();  // AB2 history, first touch, a developing wake
  double seconds = 0, flow_seconds = 0, poisson_seconds = 0, poisson_iterations = 0, steps = 0;
  for (auto _ : bench) {
    const auto start = std::chrono::steady_clock::now();
    const MothStepRecord r = flow.Step();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    flow_seconds += r.flow.seconds_advection_diffusion + r.flow.seconds_poisson + r.flow.seconds_other;
    poisson_seconds += r.flow.seconds_poisson;
    poisson_iterations += r.flow.poisson_cycles;
    ++steps;
  }
  bench.counters["cells"] = static_cast<double>(grid.cells());
  bench.counters["steps_per_wingbeat"] = steps_per_wingbeat;
  bench.counters["ms_per_step"] = 1e3 * seconds / steps;
  bench.counters["flow_ms_per_step"] = 1e3 * flow_seconds / steps;
  bench.counters["poisson_ms_per_step"] = 1e3 * poisson_seconds / steps;
  bench.counters["poisson_iterations_per_step"] = poisson_iterations / steps;
  bench.counters["bodies_and_loads_ms_per_step"] = 1e3 * (seconds - flow_seconds) / steps;
  bench.counters["s_per_wingbeat"] = seconds / steps * steps_per_wingbeat;
}

BENCHMARK(BM_MothHoverFixedBody)->Arg(64)->Iterations(20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MothHoverFixedBody)->Arg(128)->Iterations(5)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
