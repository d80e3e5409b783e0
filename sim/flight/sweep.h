// The study's stability maps (its Figs. 9 and 13): a grid of neurosensory controllers, each
// simulated for the scenario's duration (flight_run.h) and, independently, its linearisation's
// rightmost characteristic root (linearisation.h, delay_roots.h).
//   gains:      G_C* ∈ [0, 0.29] × G_V* ∈ [0, 4.35], latencies from the scenario (study: t_C* = 0.1, t_V* = 1);
//   latencies:  t_C* ∈ [0, 1] × t_V* ∈ [0, 20], gains from the scenario (study: G_C* = 0.2, G_V* = 0.1).
// Grid points include both ends of each range. Cells run in parallel (OpenMP); nothing they share
// changes. The progress callback is called from one thread at a time.
// Several processes (app/ launches them through MPI) split a map into shares: share s of S holds
// the cells k with k % S == s. Strided rather than contiguous, because diverging cells stop early
// and fill whole regions of a map; a stride gives every share the same mix. A cell's
// result does not depend on which share ran it, so merged shares equal the whole map bit for bit.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sim/flight/controller.h"
#include "sim/flight/delay_roots.h"
#include "sim/flight/flight_run.h"
#include "sim/flight/perturbation.h"
#include "sim/flight/reduced_model.h"

namespace hoverlab {

enum class SweepVariables { kGains, kLatencies };

struct SweepOptions {
  SweepVariables vary = SweepVariables::kGains;
  int n_x = 100, n_y = 100;
  double x_min = 0, x_max = 0.29, y_min = 0, y_max = 4.35;  // G_C*, G_V* (or t_C*, t_V*)
  bool roots = true;                                        // compute growth_rate_per_s
  RootOptions root_options;
  int share_index = 0, share_count = 1;  // run only share share_index of share_count (the others keep defaults)
};

// The study's ranges for VARY.
SweepOptions StudySweep(SweepVariables vary, int n = 100);

struct SweepCell {
  ControllerSettings controller;
  double peak_tilt_rad = std::numeric_limits<double>::quiet_NaN();
  bool diverged = true;
  double growth_rate_per_s = std::numeric_limits<double>::quiet_NaN();
  bool root_refined = false;
};

struct SweepMap {
  int n_x = 0, n_y = 0;
  std::vector<double> x, y;      // grid values
  std::vector<SweepCell> cells;  // cell (i, j) at i + n_x j
  const SweepCell& at(int i, int j) const { return cells[i + n_x * j]; }
};

// TOTAL counts the work of this share only (its cells, twice with roots).
using SweepProgress = std::function<void(int done, int total)>;

SweepMap RunSweep(const ReducedModel& model, const ControllerSettings& base, const Perturbation<double>& perturbation,
                  FlightRunOptions run, const SweepOptions& options, const SweepProgress& progress = {});

// The cells of share SHARE_INDEX of SHARE_COUNT in a map of CELLS cells, in increasing order.
std::vector<int> ShareCells(int cells, int share_index, int share_count);

// A share's results as plain numbers, to send between processes: per cell of the share, in
// ShareCells order, kSweepCellResults values (peak tilt, diverged, growth rate, root refined).
constexpr int kSweepCellResults = 4;
std::vector<double> PackShareResults(const SweepMap& map, int share_index, int share_count);
// Writes PACKED (from PackShareResults with the same share) into MAP's cells.
void UnpackShareResults(const std::vector<double>& packed, int share_index, int share_count, SweepMap* map);

}  // namespace hoverlab
