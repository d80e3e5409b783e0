// A periodic angle as a Fourier series in the wingbeat phase ωt = 2π t / T:
//   f(t) = a₀ + Σₙ aₙ cos(n ω t) + bₙ sin(n ω t).
// Model files give the coefficients in degrees; the struct holds radians.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

namespace hoverlab {

struct FourierSeries {
  double mean = 0;           // a₀
  std::vector<double> cos;   // a₁, a₂, …
  std::vector<double> sin;   // b₁, b₂, …

  // Value and first two time derivatives at TIME_S for period PERIOD_S.
  template <typename T>
  T Value(T time_s, double period_s) const {
    const T omega_t = T(2 * std::numbers::pi / period_s) * time_s;
    T value = T(mean);
    for (std::size_t n = 0; n < cos.size(); ++n) value += T(cos[n]) * std::cos(T(double(n + 1)) * omega_t);
    for (std::size_t n = 0; n < sin.size(); ++n) value += T(sin[n]) * std::sin(T(double(n + 1)) * omega_t);
    return value;
  }
  double Rate(double time_s, double period_s) const;
  double Acceleration(double time_s, double period_s) const;
};

}  // namespace hoverlab
