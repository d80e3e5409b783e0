#include "sim/flight/closed_loop.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/flight/default_moth.h"

namespace hoverlab {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

TEST(ClosedLoopTest, ZeroLatencyIsTheUndelayedController) {
  const ReducedModel model = testing::DefaultReducedModel();
  const NeurosensoryGains<double> gains = GainsInSi({ControllerType::kNeurosensory, 0.2, 0.5, 0.0, 0.0}, model);
  Perturbation<double> perturbation;
  perturbation.initial_tilt_rad = 10 * kDegree;
  const double h = model.period_s / 50;
  ClosedLoopFlight<double> loop(model, ControllerType::kNeurosensory, gains, perturbation, h);
  // The same RK4 with T_C = −G_C θ̇_w − G_V (θ_w − θ_w0) read from each stage's own state.
  auto f = [&](const FlightState<double>& y) {
    const double T_C = -gains.G_C * y[kStrokePlaneRate] - gains.G_V * (y[kStrokePlane] - model.stroke_plane0_rad);
    return EvaluateFlightDynamics(model, y, HingeMode::kFree, model.trim_hinge_torque_Nm + T_C, ExternalLoad<double>{})
        .derivative;
  };
  FlightState<double> y = loop.state();
  for (int n = 0; n < 500; ++n) {
    const FlightState<double> k1 = f(y), k2 = f(y + 0.5 * h * k1), k3 = f(y + 0.5 * h * k2), k4 = f(y + h * k3);
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    loop.Step();
  }
  EXPECT_LT((loop.state() - y).norm(), 1e-12 * y.norm());
}

TEST(ClosedLoopTest, LatencyHoldsTheInitialStateUntilItHasPassed) {
  // Constant history: until t_C the rate term sees θ̇_w(0) = 0, until t_V the angle term sees the
  // initial tilt, so T_C = −G_V Δ exactly at every node before min(t_C, t_V).
  const ReducedModel model = testing::DefaultReducedModel();
  const NeurosensoryGains<double> gains = GainsInSi({ControllerType::kNeurosensory, 0.2, 0.1, 0.5, 1.0}, model);
  Perturbation<double> perturbation;
  perturbation.initial_tilt_rad = 5 * kDegree;
  ClosedLoopFlight<double> loop(model, ControllerType::kNeurosensory, gains, perturbation, model.period_s / 50);
  for (int n = 0; n < 25; ++n) {
    EXPECT_NEAR(loop.ControlTorque(loop.Current()), -gains.G_V * perturbation.initial_tilt_rad, 1e-18) << n;
    loop.Step();
  }
  loop.Step();  // past t_C = T/2 the rate term acts
  EXPECT_GT(std::abs(loop.ControlTorque(loop.Current()) + gains.G_V * perturbation.initial_tilt_rad), 1e-9);
}

TEST(ClosedLoopTest, ConstrainedControllersKeepTheirConstraint) {
  const ReducedModel model = testing::DefaultReducedModel();
  Perturbation<double> perturbation;
  perturbation.initial_tilt_rad = 10 * kDegree;
  ClosedLoopFlight<double> locked(model, ControllerType::kOpenLoop, {}, perturbation, model.period_s / 50);
  ClosedLoopFlight<double> held(model, ControllerType::kIdealised, {}, perturbation, model.period_s / 50);
  for (int n = 0; n < 500; ++n) {
    locked.Step();
    held.Step();
  }
  EXPECT_NEAR(locked.state()[kStrokePlane] - locked.state()[kBodyPitch],
              model.stroke_plane0_rad - model.body_pitch0_rad, 1e-12);
  EXPECT_EQ(held.state()[kStrokePlane], model.stroke_plane0_rad);
  EXPECT_GT(std::abs(held.state()[kBodyPitch] - model.body_pitch0_rad), 1e-3);  // the body did move
}

TEST(ClosedLoopTest, DifferentiableWithRespectToGainsAndLatencies) {
  // Forward-mode derivatives through the model, the controller and the delay buffer agree with
  // central differences of double runs (step 1e-6 of the parameter: truncation ~1e-12, rounding
  // ~1e-10 relative), here of θ_b after 5 wingbeats of a stable cell. The latencies keep
  // every stage's delayed time off the nodes (t_C = 6.17 h), where the interpolated rate has a kink in the delay with
  // respect to t_C and G_C.
  using Jet = ceres::Jet<double, 2>;
  const ReducedModel model = testing::DefaultReducedModel();
  const NeurosensoryGains<double> base = GainsInSi({ControllerType::kNeurosensory, 0.2, 0.1, 0.1234, 1.2345}, model);
  Perturbation<double> perturbation;
  perturbation.initial_tilt_rad = 10 * kDegree;
  const double h = model.period_s / 50;
  auto run_double = [&](const NeurosensoryGains<double>& g) {
    ClosedLoopFlight<double> loop(model, ControllerType::kNeurosensory, g, perturbation, h);
    for (int n = 0; n < 250; ++n) loop.Step();
    return loop.state()[kBodyPitch];
  };
  NeurosensoryGains<Jet> jets{Jet(base.G_C, 1), Jet(base.G_V), Jet(base.t_C_s, 0), Jet(base.t_V_s)};
  Perturbation<Jet> jet_perturbation;
  jet_perturbation.initial_tilt_rad = Jet(perturbation.initial_tilt_rad);
  ClosedLoopFlight<Jet> loop(model, ControllerType::kNeurosensory, jets, jet_perturbation, h);
  for (int n = 0; n < 250; ++n) loop.Step();
  const Jet theta = loop.state()[kBodyPitch];
  EXPECT_NEAR(theta.a, run_double(base), 1e-12);  // the same arithmetic, up to contraction

  NeurosensoryGains<double> plus = base, minus = base;
  const double dt = 1e-6 * base.t_C_s;
  plus.t_C_s += dt;
  minus.t_C_s -= dt;
  const double by_t_C = (run_double(plus) - run_double(minus)) / (2 * dt);
  plus = minus = base;
  const double dg = 1e-6 * base.G_C;
  plus.G_C += dg;
  minus.G_C -= dg;
  const double by_G_C = (run_double(plus) - run_double(minus)) / (2 * dg);
  EXPECT_NEAR(theta.v[0], by_t_C, 1e-5 * std::abs(by_t_C));
  EXPECT_NEAR(theta.v[1], by_G_C, 1e-5 * std::abs(by_G_C));
}

}  // namespace
}  // namespace hoverlab
