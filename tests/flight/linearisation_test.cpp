#include "sim/flight/linearisation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "core/dense_solvers.h"
#include "sim/flight/two_body_dynamics.h"
#include "tests/flight/default_moth.h"

namespace hoverlab {
namespace {

std::vector<std::complex<double>> Sorted(const Eigen::VectorXcd& v) {
  std::vector<std::complex<double>> roots(v.data(), v.data() + v.size());
  std::sort(roots.begin(), roots.end(),
            [](auto a, auto b) { return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag(); });
  return roots;
}

TEST(LinearisationTest, PurePitchCaseIsTheClassicHoveringModel) {
  // Centre of mass at the hinge, massless wings locked to the body, stroke plane horizontal, and
  // only X_u, Z_w, M_u, M_q (MODEL.md): the pitch–surge roots are those of
  //   s³ − (X_u/m + M_q/I) s² + (X_u M_q/(m I)) s + g M_u/I,
  // and heave adds s = Z_w/m.
  ReducedModel p;
  p.body_mass_kg = 1.6e-3;
  p.body_inertia_kg_m2 = 2.5e-7;
  p.body_pitch0_rad = 0.6;
  p.stroke_plane0_rad = 0.0;
  p.wing_length_m = 0.044;
  const double X_u = -5.3e-3, Z_w = -3.7e-3, M_u = 1.15e-5, M_q = -3.3e-7;  // the quasi-steady moth's
  p.D_F << X_u, 0, 0, 0, Z_w, 0;
  p.D_M << M_u, 0, M_q;
  SetEquilibriumTrim(&p);
  const double m = p.body_mass_kg, I = p.body_inertia_kg_m2, g = p.gravity_m_s2;

  const LinearDelaySystem system = LinearisedClosedLoop(p, {ControllerType::kOpenLoop});
  ASSERT_EQ(system.A0.rows(), 4);
  const auto ours = Sorted(Eigenvalues(system.A0));

  Eigen::Matrix3d companion = Eigen::Matrix3d::Zero();  // of s³ + a2 s² + a1 s + a0
  const double a2 = -(X_u / m + M_q / I), a1 = X_u * M_q / (m * I), a0 = g * M_u / I;
  companion << -a2, -a1, -a0, 1, 0, 0, 0, 1, 0;
  Eigen::VectorXcd expected(4);
  expected << Eigenvalues(companion), std::complex<double>(Z_w / m, 0);
  const auto classic = Sorted(expected);
  for (int k = 0; k < 4; ++k) {
    // Round-off: the roots are ~10/s, the matrices hold entries up to ~50/s².
    EXPECT_LT(std::abs(ours[k] - classic[k]), 1e-11 * (1 + std::abs(classic[k]))) << ours[k] << " " << classic[k];
  }
  // The classic verdict: M_u > 0 makes hovering unstable in pitch.
  EXPECT_GT(ours.back().real(), 0);
}

TEST(LinearisationTest, AutomaticDerivativesMatchCentralDifferences) {
  const ReducedModel model = testing::DefaultReducedModel();
  const OpenLoopJacobian J = JacobianAtTrim(model, HingeMode::kFree);
  FlightState<double> y0 = FlightState<double>::Zero();
  y0[kBodyPitch] = model.body_pitch0_rad;
  y0[kStrokePlane] = model.stroke_plane0_rad;
  auto f = [&](const FlightState<double>& y, double T_h) {
    return EvaluateFlightDynamics(model, y, HingeMode::kFree, T_h, ExternalLoad<double>{}).derivative;
  };
  EXPECT_LT(J.f.norm(), 1e-9);  // an equilibrium (see reduced_model_test for the tight version)
  for (int i = 0; i < 8; ++i) {
    const double h = 1e-6;
    FlightState<double> plus = y0, minus = y0;
    plus[i] += h;
    minus[i] -= h;
    const FlightState<double> column =
        (f(plus, model.trim_hinge_torque_Nm) - f(minus, model.trim_hinge_torque_Nm)) / (2 * h);
    // Truncation ~h² f''' and rounding ~1e-16 |f|/h: 1e-6 of the column's size.
    EXPECT_LT((J.A.col(i) - column).norm(), 1e-6 * (1 + column.norm())) << i;
  }
  const double dT = 1e-6 * model.trim_hinge_torque_Nm;
  const FlightState<double> by_torque =
      (f(y0, model.trim_hinge_torque_Nm + dT) - f(y0, model.trim_hinge_torque_Nm - dT)) / (2 * dT);
  EXPECT_LT((J.b - by_torque).norm(), 1e-6 * by_torque.norm());
  // The hinge position is cyclic.
  EXPECT_EQ(J.A.col(kHingeX).norm(), 0.0);
  EXPECT_EQ(J.A.col(kHingeZ).norm(), 0.0);
}

TEST(LinearisationTest, NeurosensoryTermsCarryTheGainsAndLatencies) {
  const ReducedModel model = testing::DefaultReducedModel();
  const ControllerSettings c{ControllerType::kNeurosensory, 0.2, 0.1, 0.1, 1.0};
  const LinearDelaySystem system = LinearisedClosedLoop(model, c);
  ASSERT_EQ(system.A0.rows(), 6);
  ASSERT_EQ(system.terms.size(), 2u);
  const NeurosensoryGains<double> g = GainsInSi(c, model);
  EXPECT_EQ(system.terms[0].delay_s, g.t_C_s);
  EXPECT_EQ(system.terms[1].delay_s, g.t_V_s);
  EXPECT_EQ(system.terms[0].C(0, kStrokePlaneRate - 2), -g.G_C);
  EXPECT_EQ(system.terms[1].C(0, kStrokePlane - 2), -g.G_V);
  // The torque accelerates the wings forward and the body backward.
  EXPECT_GT(system.terms[0].B(kStrokePlaneRate - 2, 0), 0);
  EXPECT_LT(system.terms[0].B(kBodyPitchRate - 2, 0), 0);
}

// The G_C* where the rightmost root crosses zero above Case 1's 0.2 (bisection to 1e-4).
double UpperRateGainBoundary(const ReducedModel& model) {
  auto growth = [&](double G_C_star) {
    return RightmostRoot(LinearisedClosedLoop(model, {ControllerType::kNeurosensory, G_C_star, 0.1, 0.1, 1.0}))
        .growth_rate_per_s();
  };
  double lo = 0.2, hi = 2.0;
  if (!(growth(lo) < 0 && growth(hi) > 0)) return NAN;
  while (hi - lo > 1e-4) (growth(0.5 * (lo + hi)) < 0 ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

TEST(LinearisationTest, UpperRateGainBoundaryScalesWithTheWingInertia) {
  // MODEL.md: delayed rate feedback on an inertia loses stability near G_C ≈ π I_eff / (2 t_C), so
  // the boundary moves in proportion to I_w (the wings' share of I_eff dominates). Doubling I_w
  // nearly doubles it; the estimate itself is within 15 % (it ignores the aerodynamic damping and
  // the body's reaction).
  const ReducedModel model = testing::DefaultReducedModel();
  const double J_w = model.wing_inertia_kg_m2 + model.wing_mass_kg * model.wing_com_in_stroke_plane_m.squaredNorm();
  const double estimate = std::numbers::pi * J_w / (2 * 0.1 * model.period_s) / model.rate_gain_scale();
  const double boundary = UpperRateGainBoundary(model);
  EXPECT_NEAR(boundary, estimate, 0.15 * estimate);
  ReducedModel heavy = model;
  heavy.wing_inertia_kg_m2 *= 2;
  EXPECT_NEAR(UpperRateGainBoundary(heavy) / boundary, 2.0, 0.2);
}

}  // namespace
}  // namespace hoverlab
