// The study's stability maps (its Figs. 9 and 13): a grid of neurosensory controllers, each
// simulated for the scenario's duration (flight_run.h) and, independently, its linearisation's
// rightmost characteristic root (linearisation.h, delay_roots.h).
//   gains:      G_C* ∈ [0, 0.29] × G_V* ∈ [0, 4.35], latencies from the scenario (study: t_C* = 0.1, t_V* = 1);
//   latencies:  t_C* ∈ [0, 1] × t_V* ∈ [0, 20], gains from the scenario (study: G_C* = 0.2, G_V* = 0.1).
// Grid points include both ends of each range. Cells run in parallel (OpenMP); nothing they share
// changes. The progress callback is called from one thread at a time.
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

using SweepProgress = std::function<void(int done, int total)>;

SweepMap RunSweep(const ReducedModel& model, const ControllerSettings& base, const Perturbation<double>& perturbation,
                  FlightRunOptions run, const SweepOptions& options, const SweepProgress& progress = {});

}  // namespace hoverlab
