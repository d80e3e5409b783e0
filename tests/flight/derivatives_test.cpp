#include "sim/flight/derivatives.h"

#include <gtest/gtest.h>

#include <cmath>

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
