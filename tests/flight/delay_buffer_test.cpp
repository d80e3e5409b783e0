#include "sim/flight/delay_buffer.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>

namespace hoverlab {
namespace {

constexpr double kStep = 0.01;

// A history of N steps of y(t) with exact slopes, and a stage AHEAD after the newest node.
template <typename F, typename D>
DelayBuffer<double> Fill(F y, D dy, int n) {
  DelayBuffer<double> buffer(kStep);
  for (int k = 0; k <= n; ++k) buffer.Push(y(k * kStep), dy(k * kStep));
  return buffer;
}

TEST(DelayBufferTest, ExactForLinearAndCubicHistories) {
  const int n = 50;
  const double t_n = n * kStep;
  auto linear = [](double t) { return 0.3 - 2.0 * t; };
  auto linear_rate = [](double) { return -2.0; };
  auto cubic = [](double t) { return 1 + t - 3 * t * t + 5 * t * t * t; };
  auto cubic_rate = [](double t) { return 1 - 6 * t + 15 * t * t; };
  const DelayBuffer<double> lin = Fill(linear, linear_rate, n), cub = Fill(cubic, cubic_rate, n);
  for (double ahead : {0.0, 0.5 * kStep, kStep}) {
    for (double delay = 0; delay <= 0.3; delay += 0.00137) {
      const double t = t_n + ahead - delay;
      const DelayedSample<double> a = lin.Lookup(delay, ahead, linear(t_n + ahead), linear_rate(t_n + ahead));
      EXPECT_NEAR(a.value, linear(t), 1e-14);
      EXPECT_NEAR(a.rate, linear_rate(t), 1e-12);
      const DelayedSample<double> b = cub.Lookup(delay, ahead, cubic(t_n + ahead), cubic_rate(t_n + ahead));
      EXPECT_NEAR(b.value, cubic(t), 1e-13);
      EXPECT_NEAR(b.rate, cubic_rate(t), 1e-11);
    }
  }
}

TEST(DelayBufferTest, HistoryIsConstantBeforeTimeZero) {
  const DelayBuffer<double> buffer = Fill([](double t) { return 2 + t; }, [](double) { return 1.0; }, 10);
  for (double delay : {0.1 + 1e-9, 0.2, 5.0}) {
    const DelayedSample<double> s = buffer.Lookup(delay, 0.0, 2.1, 1.0);
    EXPECT_EQ(s.value, 2.0);
    EXPECT_EQ(s.rate, 1.0);
  }
}

TEST(DelayBufferTest, ZeroDelayReturnsTheStageItself) {
  const DelayBuffer<double> buffer =
      Fill([](double t) { return std::sin(t); }, [](double t) { return std::cos(t); }, 10);
  for (double ahead : {0.0025, 0.005, 0.01}) {
    const DelayedSample<double> s = buffer.Lookup(0.0, ahead, 0.123456789, -9.87654321);
    EXPECT_EQ(s.value, 0.123456789);
    EXPECT_EQ(s.rate, -9.87654321);
  }
}

TEST(DelayBufferTest, ContinuousInTheDelay) {
  // A history that no cubic reproduces, scanned finely across nodes, t = 0 and the stage interval:
  // consecutive lookups differ by at most a Lipschitz bound times the delay increment (value: its
  // rate; rate: the interpolant's second derivative, bounded by a few times max |ÿ| = ω²).
  const double w = 40;
  auto y = [w](double t) { return std::sin(w * t); };
  auto dy = [w](double t) { return w * std::cos(w * t); };
  const int n = 20;
  const DelayBuffer<double> buffer = Fill(y, dy, n);
  const double ahead = 0.5 * kStep, t_stage = n * kStep + ahead;
  const double delta = 1e-6;
  DelayedSample<double> previous = buffer.Lookup(0.0, ahead, y(t_stage), dy(t_stage));
  for (double delay = delta; delay < t_stage + 0.02; delay += delta) {
    const DelayedSample<double> s = buffer.Lookup(delay, ahead, y(t_stage), dy(t_stage));
    ASSERT_LE(std::abs(s.value - previous.value), 1.01 * w * delta) << delay;
    ASSERT_LE(std::abs(s.rate - previous.rate), 3 * w * w * delta) << delay;
    previous = s;
  }
}

TEST(DelayBufferTest, DifferentiableWithRespectToTheDelay) {
  // d/dτ y(t − τ) = −ẏ(t − τ): the derivative part of a Jet delay carries it through.
  using Jet = ceres::Jet<double, 1>;
  DelayBuffer<Jet> buffer(kStep);
  auto y = [](double t) { return 1 + t - 3 * t * t + 5 * t * t * t; };
  auto dy = [](double t) { return 1 - 6 * t + 15 * t * t; };
  for (int k = 0; k <= 30; ++k) buffer.Push(Jet(y(k * kStep)), Jet(dy(k * kStep)));
  const double t_n = 30 * kStep;
  for (double delay : {0.0031, 0.0123, 0.2}) {
    const DelayedSample<Jet> s = buffer.Lookup(Jet(delay, 0), 0.0, Jet(y(t_n)), Jet(dy(t_n)));
    EXPECT_NEAR(s.value.v[0], -dy(t_n - delay), 1e-11);
  }
}

}  // namespace
}  // namespace hoverlab
