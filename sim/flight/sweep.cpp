#include "sim/flight/sweep.h"

#include <atomic>
#include <cassert>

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
  const std::vector<int> share = ShareCells(cells, options.share_index, options.share_count);
  const int share_cells = static_cast<int>(share.size());
  const int total = share_cells * (options.roots ? 2 : 1);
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
  for (int s = 0; s < share_cells; ++s) {
    SweepCell& cell = map.cells[share[s]];
    const FlightRun result = RunFlight(model, cell.controller, perturbation, run);
    cell.peak_tilt_rad = result.peak_tilt_rad;
    cell.diverged = result.diverged;
    tick();
  }
  if (options.roots) {
#pragma omp parallel for schedule(dynamic, 4)
    for (int s = 0; s < share_cells; ++s) {
      SweepCell& cell = map.cells[share[s]];
      const CharacteristicRoot root = RightmostRoot(LinearisedClosedLoop(model, cell.controller), options.root_options);
      cell.growth_rate_per_s = root.growth_rate_per_s();
      cell.root_refined = root.refined;
      tick();
    }
  }
  return map;
}

std::vector<int> ShareCells(int cells, int share_index, int share_count) {
  assert(share_count >= 1 && share_index >= 0 && share_index < share_count);
  std::vector<int> share;
  share.reserve(cells / share_count + 1);
  for (int k = share_index; k < cells; k += share_count) share.push_back(k);
  return share;
}

std::vector<double> PackShareResults(const SweepMap& map, int share_index, int share_count) {
  std::vector<double> packed;
  for (int k : ShareCells(static_cast<int>(map.cells.size()), share_index, share_count)) {
    const SweepCell& cell = map.cells[k];
    packed.insert(packed.end(), {cell.peak_tilt_rad, cell.diverged ? 1.0 : 0.0, cell.growth_rate_per_s,
                                 cell.root_refined ? 1.0 : 0.0});
  }
  return packed;
}

void UnpackShareResults(const std::vector<double>& packed, int share_index, int share_count, SweepMap* map) {
  const std::vector<int> share = ShareCells(static_cast<int>(map->cells.size()), share_index, share_count);
  assert(packed.size() == share.size() * kSweepCellResults);
  for (std::size_t s = 0; s < share.size(); ++s) {
    const double* values = &packed[s * kSweepCellResults];
    SweepCell& cell = map->cells[share[s]];
    cell.peak_tilt_rad = values[0];
    cell.diverged = values[1] != 0;
    cell.growth_rate_per_s = values[2];
    cell.root_refined = values[3] != 0;
  }
}

}  // namespace hoverlab
