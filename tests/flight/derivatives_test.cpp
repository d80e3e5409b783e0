#include "sim/flight/derivatives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/input_error.h"

namespace hoverlab {
namespace {

const MothModel& Trimmed() {
  static const MothModel model = LoadMothModel(std::string(HOVERLAB_DATA_DIR) + "/moth/manduca_trimmed.json");
  return model;
}

TEST(DerivativesTest, HalvingTheDeltasChangesThemByUnderOnePercent) {
  const AeroDerivatives d = QuasiSteadyDerivatives(Trimmed());
  DerivativeOptions half;
  half.delta_u_m_s = half.delta_w_m_s = 0.005;
  half.delta_q_rad_s = 0.005;
  const AeroDerivatives h = QuasiSteadyDerivatives(Trimmed(), half);
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(h.D_F(i, j), d.D_F(i, j), 0.01 * std::abs(d.D_F(i, j))) << i << "," << j;
    EXPECT_NEAR(h.D_M(0, j), d.D_M(0, j), 0.01 * std::abs(d.D_M(0, j))) << j;
  }
}

// The differencing shared by the quasi-steady and the CFD derivatives, on an analytic response
// F(x) = F0 + A x + (even terms) + K x³ (elementwise cube, x = (u, w, q)): the central difference
// cancels the constant and the even terms exactly and leaves the cubic's K_ij δ_j², so the result
// is A + K δ² to round-off (|F| ε / δ ≈ 1e-15 here; the K δ² terms are 2e-6 and more).
TEST(DerivativesTest, CentralDifferencesLeaveOnlyTheCubicTermsDeltaSquared) {
  const Eigen::Vector3d f0(2e-3, 1.5e-2, -3e-5);
  Eigen::Matrix3d a, k;
  a << -2e-3, 4e-4, 1e-5,  //
      3e-4, -5e-3, 2e-6,   //
      6e-5, -1e-5, -4e-6;
  k << 0.5, -0.2, 0.1,  //
      0.3, 0.4, -0.6,   //
      -0.05, 0.02, 0.01;
  std::vector<Eigen::Vector3d> calls;
  auto mean = [&](const BodyMotion& m) {
    const Eigen::Vector3d x(m.u_m_s, m.w_m_s, m.q_rad_s);
    calls.push_back(x);
    const double even = 7 * x.squaredNorm() + 3 * x.x() * x.y();
    return Eigen::Vector3d(f0 + a * x + Eigen::Vector3d::Constant(even) + k * x.array().cube().matrix());
  };
  DerivativeSteps steps;
  steps.delta_u_m_s = 0.02;
  steps.delta_w_m_s = 0.01;
  steps.delta_q_rad_s = 0.05;
  const AeroDerivatives d = CentralDifferenceDerivatives(mean, steps);
  EXPECT_NEAR(d.trim_force_N.x(), f0.x(), 1e-18);
  EXPECT_NEAR(d.trim_force_N.y(), f0.y(), 1e-18);
  EXPECT_NEAR(d.trim_moment_Nm, f0.z(), 1e-18);
  const double delta[3] = {0.02, 0.01, 0.05};
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      const double expected = a(i, j) + k(i, j) * delta[j] * delta[j];
      const double got = i < 2 ? d.D_F(i, j) : d.D_M(0, j);
      EXPECT_NEAR(got, expected, 1e-12) << i << "," << j;
    }
  }
  EXPECT_DOUBLE_EQ(d.delta_u_m_s, 0.02);
  EXPECT_DOUBLE_EQ(d.delta_q_rad_s, 0.05);
  // Seven evaluations in the documented order: trim, +δu, −δu, +δw, −δw, +δq, −δq.
  ASSERT_EQ(calls.size(), 7u);
  EXPECT_EQ(calls[0], Eigen::Vector3d::Zero());
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(calls[1 + 2 * j], Eigen::Vector3d::Unit(j) * delta[j]);
    EXPECT_EQ(calls[2 + 2 * j], -Eigen::Vector3d::Unit(j) * delta[j]);
  }
  steps.delta_w_m_s = 0;
  EXPECT_THROW(CentralDifferenceDerivatives(mean, steps), InputError);
}

TEST(DerivativesTest, HoverDerivativesHaveTheClassicSigns) {
  const AeroDerivatives d = QuasiSteadyDerivatives(Trimmed());
  EXPECT_LT(d.D_F(0, 0), 0);  // X_u: drag against surge
  EXPECT_LT(d.D_F(1, 1), 0);  // Z_w: damping of heave
  EXPECT_GT(d.D_M(0, 0), 0);  // M_u: nose-up with forward speed, the source of hover's pitch instability
  EXPECT_LT(d.D_M(0, 2), 0);  // M_q: pitch damping
  // The trim force is the weight carried in the stroke-plane frame, F_s* = R(β₀)ᵀ(0, m g), up to
  // the difference between the trim's 512-phase and the derivatives' 4096-phase cycle means.
  const double weight = Trimmed().total_mass_kg * Trimmed().gravity_m_s2;
  EXPECT_NEAR(d.trim_force_N.x(), weight * std::sin(Trimmed().stroke_plane_rad), 0.01 * weight);
  EXPECT_NEAR(d.trim_force_N.y(), weight * std::cos(Trimmed().stroke_plane_rad), 0.01 * weight);
}

TEST(DerivativesTest, LinearisationPredictsASmallPerturbation) {
  const AeroDerivatives d = QuasiSteadyDerivatives(Trimmed());
  const WingLoads perturbed = CycleMeanLoads(Trimmed(), BodyMotion{0.02, -0.01, 0.05}, 256);
  const Eigen::Vector3d delta(0.02, -0.01, 0.05);
  const Eigen::Vector2d predicted = d.trim_force_N + d.D_F * delta;
  // Second-order remainder: a few per cent of the first-order change at most.
  const double change = (d.D_F * delta).norm();
  EXPECT_NEAR(perturbed.force_N.x(), predicted.x(), 0.05 * change);
  EXPECT_NEAR(perturbed.force_N.z(), predicted.y(), 0.05 * change);
}

TEST(DerivativesTest, RefusesNonPositiveDeltas) {
  DerivativeOptions bad;
  bad.delta_q_rad_s = 0;
  EXPECT_THROW(QuasiSteadyDerivatives(Trimmed(), bad), InputError);
}

}  // namespace
}  // namespace hoverlab
