// The history of a delayed signal (the stroke-plane angle θ_w of paper Eq. 15), sampled at the
// integrator's nodes t_k = k h with its value y_k and slope ẏ_k. A delayed time t falls in some
// interval [t_k, t_k + H]; with s = (t − t_k)/H the value is the cubic Hermite interpolant
//
//   y(t) = y_{k+1} + h00(s) (y_k − y_{k+1}) + H (h10(s) ẏ_k + h11(s) ẏ_{k+1}),
//   h00 = 2s³ − 3s² + 1,  h10 = s³ − 2s² + s,  h11 = s³ − s²,
//
// exact for cubic histories, and the delayed rate is its derivative, which equals ẏ at every node,
// so value and rate are continuous in the delay (a fitter can differentiate with respect to it).
// Two ends:
//   - before t = 0 the history is constant: the initial value and slope (MODEL.md);
//   - after the newest node t_n, inside a Runge–Kutta stage at t_n + a, the interval is [t_n, t_n + a]
//     with the stage's own value and slope at its right end, so that a zero delay returns the
//     stage's state exactly — the undelayed controller.
#pragma once

#include <cassert>
#include <cmath>
#include <vector>

#include "sim/flight/scalar.h"

namespace hoverlab {

template <typename T>
struct DelayedSample {
  T value, rate;
};

template <typename T>
class DelayBuffer {
 public:
  explicit DelayBuffer(double step_s) : step_s_(step_s) {}

  void Reserve(int nodes) {
    values_.reserve(nodes);
    rates_.reserve(nodes);
  }
  // Appends node k = size() at t_k = k h.
  void Push(const T& value, const T& rate) {
    values_.push_back(value);
    rates_.push_back(rate);
  }
  int size() const { return static_cast<int>(values_.size()); }
  double step_s() const { return step_s_; }
  // The nodes' values and slopes, oldest first (a checkpoint stores them and pushes them back).
  const std::vector<T>& values() const { return values_; }
  const std::vector<T>& rates() const { return rates_; }

  // The value and rate at t_n + ahead_s − delay_s, t_n the newest node's time, where the running
  // stage at t_n + ahead_s (ahead_s ≥ 0) has VALUE_AHEAD and RATE_AHEAD.
  DelayedSample<T> Lookup(const T& delay_s, double ahead_s, const T& value_ahead, const T& rate_ahead) const {
    assert(!values_.empty() && ahead_s >= 0 && ValueOf(delay_s) >= 0);
    const int newest = size() - 1;
    const T back_s = delay_s - ahead_s;  // how far before t_n
    if (ValueOf(back_s) < 0) {
      const T s = 1.0 - delay_s / ahead_s;
      return Hermite(s, ahead_s, values_[newest], rates_[newest], value_ahead, rate_ahead);
    }
    const T position = static_cast<double>(newest) - back_s / step_s_;  // in steps from t = 0
    if (ValueOf(position) <= 0) return {values_[0], rates_[0]};
    int k = static_cast<int>(std::floor(ValueOf(position)));
    if (k > newest - 1) k = newest - 1;
    const T s = position - static_cast<double>(k);
    return Hermite(s, step_s_, values_[k], rates_[k], values_[k + 1], rates_[k + 1]);
  }

 private:
  static DelayedSample<T> Hermite(const T& s, double H, const T& y0, const T& m0, const T& y1, const T& m1) {
    const T s2 = s * s, s3 = s2 * s;
    const T h00 = 2.0 * s3 - 3.0 * s2 + 1.0, h10 = s3 - 2.0 * s2 + s, h11 = s3 - s2;
    const T d00 = 6.0 * s2 - 6.0 * s, d10 = 3.0 * s2 - 4.0 * s + 1.0, d11 = 3.0 * s2 - 2.0 * s;
    const T dy = y0 - y1;
    return {y1 + h00 * dy + H * (h10 * m0 + h11 * m1), d00 * dy / H + d10 * m0 + d11 * m1};
  }

  double step_s_;
  std::vector<T> values_, rates_;
};

}  // namespace hoverlab
