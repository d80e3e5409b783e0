#include "sim/flight/stability_measure.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hoverlab {

void CycleMeans::Add(double value) {
  if (nodes_ == 0) {
    first_ = value;
    sum_ = 0;
    nodes_ = 1;
    return;
  }
  sum_ += value;
  if (nodes_ == nodes_per_cycle_) {
    // value closes this cycle and opens the next: half of each end node.
    means_.push_back((sum_ - 0.5 * value + 0.5 * first_) / nodes_per_cycle_);
    first_ = value;
    sum_ = 0;
    nodes_ = 1;
  } else {
    ++nodes_;
  }
}

double PeakDeviationFromFirst(const std::vector<double>& means) {
  if (means.empty()) return std::numeric_limits<double>::quiet_NaN();
  double peak = 0;
  for (double mean : means) peak = std::max(peak, std::abs(mean - means.front()));
  return peak;
}

}  // namespace hoverlab
