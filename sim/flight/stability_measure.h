// The stability measure of the study's Figs. 9 and 13 (MODEL.md): over the run, the peak of
// |β̄_n − β̄_0|, where β̄_n is the stroke-plane angle averaged over wingbeat n (n = 0 the first).
// Cycle means use the trapezoidal rule over the integrator's N nodes per wingbeat,
//   β̄_n = (1/N) (½ β_{nN} + β_{nN+1} + … + β_{nN+N−1} + ½ β_{(n+1)N}),
// which is exact for the linearised model's smooth signals to O(h²).
#pragma once

#include <vector>

namespace hoverlab {

class CycleMeans {
 public:
  explicit CycleMeans(int nodes_per_cycle) : nodes_per_cycle_(nodes_per_cycle) {}
  // The value at the next node (the first call is t = 0).
  void Add(double value);
  // Means of the completed cycles.
  const std::vector<double>& means() const { return means_; }

 private:
  int nodes_per_cycle_;
  int nodes_ = 0;
  double sum_ = 0, first_ = 0;
  std::vector<double> means_;
};

// max_n |means[n] − means[0]|; NaN without a completed cycle.
double PeakDeviationFromFirst(const std::vector<double>& means);

}  // namespace hoverlab
