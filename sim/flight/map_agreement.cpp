#include "sim/flight/map_agreement.h"

#include <cmath>

namespace hoverlab {

bool SimulatedUnstable(const SweepCell& cell, double tilt_threshold_rad) {
  return cell.diverged || !(cell.peak_tilt_rad < tilt_threshold_rad);
}

MapAgreement CompareWithRoots(const SweepMap& map, const AgreementOptions& options) {
  MapAgreement agreement;
  const double A = std::abs(options.initial_tilt_rad);
  agreement.threshold_growth_rate_per_s =
      A > 0 && A < options.tilt_threshold_rad ? std::log(options.tilt_threshold_rad / A) / options.duration_s : 0.0;
  agreement.band_per_s = 1.0 / options.duration_s;
  for (const SweepCell& cell : map.cells) {
    if (!std::isfinite(cell.growth_rate_per_s)) continue;
    ++agreement.cells;
    const bool simulated = SimulatedUnstable(cell, options.tilt_threshold_rad);
    const bool root = cell.growth_rate_per_s > agreement.threshold_growth_rate_per_s;
    agreement.agree_all += simulated == root;
    if (std::abs(cell.growth_rate_per_s - agreement.threshold_growth_rate_per_s) >= agreement.band_per_s) {
      ++agreement.cells_away;
      agreement.agree_away += simulated == root;
    }
  }
  return agreement;
}

}  // namespace hoverlab
