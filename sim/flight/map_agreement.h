// How far a simulated stability map agrees with the characteristic roots (MODEL.md).
//
// Simulated verdict: unstable when the run diverged or its peak tilt reached the threshold
// (20°, the study's bifurcation). Root verdict: unstable when the rightmost root's real part σ
// exceeds the growth rate that the threshold implies: a mode that starts at the initial tilt A
// reaches the threshold θ_thr within the run's duration D when
//   σ > σ_thr = ln(θ_thr / A) / D      (σ_thr = 0 when the perturbation has no initial tilt),
// so a 20-wingbeat threshold calls slowly growing modes (0 < σ < σ_thr) stable, as it should.
// A cell is "away from the boundary" when |σ − σ_thr| ≥ 1/D: its mode ends the run more than a
// factor e above or below the threshold-implied amplitude. Only those cells are compared.
#pragma once

#include <numbers>

#include "sim/flight/sweep.h"

namespace hoverlab {

struct AgreementOptions {
  double tilt_threshold_rad = 20.0 * std::numbers::pi / 180.0;
  double duration_s = 0.8;      // D
  double initial_tilt_rad = 0;  // A
};

struct MapAgreement {
  double threshold_growth_rate_per_s = 0;  // σ_thr
  double band_per_s = 0;                   // 1/D
  int cells = 0;                           // with a root
  int cells_away = 0;                      // compared
  int agree_away = 0;
  int agree_all = 0;  // over every cell with a root, for the record
  double fraction_away() const { return cells_away ? double(agree_away) / cells_away : 0.0; }
  double fraction_all() const { return cells ? double(agree_all) / cells : 0.0; }
};

bool SimulatedUnstable(const SweepCell& cell, double tilt_threshold_rad);

MapAgreement CompareWithRoots(const SweepMap& map, const AgreementOptions& options);

}  // namespace hoverlab
