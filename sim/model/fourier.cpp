#include "sim/model/fourier.h"

namespace hoverlab {

double FourierSeries::Rate(double time_s, double period_s) const {
  const double omega = 2 * std::numbers::pi / period_s;
  double rate = 0;
  for (std::size_t n = 0; n < cos.size(); ++n) rate -= cos[n] * static_cast<double>(n + 1) * omega * std::sin(static_cast<double>(n + 1) * omega * time_s);
  for (std::size_t n = 0; n < sin.size(); ++n) rate += sin[n] * static_cast<double>(n + 1) * omega * std::cos(static_cast<double>(n + 1) * omega * time_s);
  return rate;
}

double FourierSeries::Acceleration(double time_s, double period_s) const {
  const double omega = 2 * std::numbers::pi / period_s;
  double acceleration = 0;
  for (std::size_t n = 0; n < cos.size(); ++n) {
    acceleration -= cos[n] * std::pow(static_cast<double>(n + 1) * omega, 2) * std::cos(static_cast<double>(n + 1) * omega * time_s);
  }
  for (std::size_t n = 0; n < sin.size(); ++n) {
    acceleration -= sin[n] * std::pow(static_cast<double>(n + 1) * omega, 2) * std::sin(static_cast<double>(n + 1) * omega * time_s);
  }
  return acceleration;
}

}  // namespace hoverlab
