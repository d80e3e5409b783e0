#include "sim/flight/sweep.h"

#include <atomic>

#include "sim/flight/linearisation.h"

namespace hoverlab {
namespace {

std::vector<double> Grid(double lo, double hi, int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = n == 1 ? lo : lo + (hi - lo) * i / (n - 1);
  return v;
}

}  // namespace

SweepOptions StudySweep(SweepVariables vary, int n) {
  SweepOptions options;
  options.vary = vary;
  options.n_x = options.n_y = n;
  if (vary == SweepVariables::kLatencies) {
    options.x_max = 1.0;
    options.y_max = 20.0;
  }
  return options;
}

SweepMap RunSweep(const ReducedModel& model, const ControllerSettings& base, const Perturbation<double>& perturbation,
                  FlightRunOptions run, const SweepOptions& options, const SweepProgress& progress) {
  SweepMap map;
  map.n_x = options.n_x;
  map.n_y = options.n_y;
  map.x = Grid(options.x_min, options.x_max, options.n_x);
  map.y = Grid(options.y_min, options.y_max, options.n_y);
  const int cells = map.n_x * map.n_y;
  map.cells.resize(cells);
  for (int j = 0; j < map.n_y; ++j) {
    for (int i = 0; i < map.n_x; ++i) {
      ControllerSettings& c = map.cells[i + map.n_x * j].controller;
      c = base;
      c.type = ControllerType::kNeurosensory;
      if (options.vary == SweepVariables::kGains) {
        c.G_C_star = map.x[i];
        c.G_V_star = map.y[j];
      } else {
        c.t_C_star = map.x[i];
        c.t_V_star = map.y[j];
      }
    }
  }
  run.record = false;
  const int total = cells * (options.roots ? 2 : 1);
  const int report_every = std::max(1, total / 200);
  std::atomic<int> done{0};
  auto tick = [&] {
    const int now = ++done;
    if (progress && (now % report_every == 0 || now == total)) {
#pragma omp critical(hoverlab_sweep_progress)
      progress(now, total);
    }
  };

#pragma omp parallel for schedule(dynamic, 4)
  for (int k = 0; k < cells; ++k) {
    SweepCell& cell = map.cells[k];
    const FlightRun result = RunFlight(model, cell.controller, perturbation, run);
    cell.peak_tilt_rad = result.peak_tilt_rad;
    cell.diverged = result.diverged;
    tick();
  }
  if (options.roots) {
#pragma omp parallel for schedule(dynamic, 4)
    for (int k = 0; k < cells; ++k) {
      SweepCell& cell = map.cells[k];
      const CharacteristicRoot root = RightmostRoot(LinearisedClosedLoop(model, cell.controller), options.root_options);
      cell.growth_rate_per_s = root.growth_rate_per_s();
      cell.root_refined = root.refined;
      tick();
    }
  }
  return map;
}

}  // namespace hoverlab
