#include "sim/flight/reduced_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/flight/two_body_dynamics.h"
#include "tests/flight/default_moth.h"

namespace hoverlab {
namespace {

FlightState<double> TrimState(const ReducedModel& model) {
  FlightState<double> y = FlightState<double>::Zero();
  y[kBodyPitch] = model.body_pitch0_rad;
  y[kStrokePlane] = model.stroke_plane0_rad;
  return y;
}

TEST(ReducedModelTest, TrimStateIsAnEquilibriumToMachinePrecision) {
  const ReducedModel model = testing::DefaultReducedModel();
  const double g = model.gravity_m_s2;
  // Natural scales: g for the hinge, the weight torque m g L on the lighter (wing) inertia for the
  // angles. The residual is a sum of a few products of O(1) terms, so 1e-14 of a scale is a handful
  // of rounding errors.
  const double angular_scale = model.angle_gain_scale() / model.wing_inertia_kg_m2;
  for (HingeMode mode : {HingeMode::kFree, HingeMode::kLocked, HingeMode::kStrokePlaneHeld}) {
    const FlightDynamics<double> d =
        EvaluateFlightDynamics(model, TrimState(model), mode, model.trim_hinge_torque_Nm, ExternalLoad<double>{});
    EXPECT_LT(std::abs(d.derivative[kHingeXRate]), 1e-14 * g);
    EXPECT_LT(std::abs(d.derivative[kHingeZRate]), 1e-14 * g);
    EXPECT_LT(std::abs(d.derivative[kBodyPitchRate]), 1e-14 * angular_scale);
    EXPECT_LT(std::abs(d.derivative[kStrokePlaneRate]), 1e-14 * angular_scale);
    // The constraints need exactly the trim torque to hold the posture.
    EXPECT_NEAR(d.hinge_torque_Nm, model.trim_hinge_torque_Nm, 1e-14 * model.angle_gain_scale());
    EXPECT_NEAR(d.aero_moment_Nm, model.trim_moment_Nm, 1e-18);
  }
}

TEST(ReducedModelTest, TrimForceCarriesTheWeightInTheLab) {
  const ReducedModel model = testing::DefaultReducedModel();
  const double weight = model.total_mass_kg() * model.gravity_m_s2;
  const double c = std::cos(model.stroke_plane0_rad), s = std::sin(model.stroke_plane0_rad);
  const Eigen::Vector2d& f = model.trim_force_in_stroke_plane_N;
  EXPECT_NEAR(c * f.x() - s * f.y(), 0.0, 1e-16 * weight);
  EXPECT_NEAR(s * f.x() + c * f.y(), weight, 1e-15 * weight);
}

TEST(ReducedModelTest, EquilibriumTrimAgreesWithTheQuasiSteadyTrimOfTheDerivativesFile) {
  // The derivatives file's F_s and M come from trimming the flapping wings (issue 4); the reduced
  // model's come from MODEL.md's equilibrium formulas. Both describe the same hover, so they agree
  // to the trim's tolerance (1e-6 of m g and m g L in trim.h; we allow 1e-4).
  const ReducedModel model = testing::DefaultReducedModel();
  const AeroDerivatives file = ReadAeroDerivatives(HOVERLAB_DATA_DIR "/moth/derivatives_quasi_steady.json");
  const double weight = model.total_mass_kg() * model.gravity_m_s2;
  EXPECT_NEAR(model.trim_force_in_stroke_plane_N.x(), file.trim_force_N.x(), 1e-4 * weight);
  EXPECT_NEAR(model.trim_force_in_stroke_plane_N.y(), file.trim_force_N.y(), 1e-4 * weight);
  EXPECT_NEAR(model.trim_moment_Nm, file.trim_moment_Nm, 1e-4 * model.angle_gain_scale());
}

TEST(ReducedModelTest, TakesMassPropertiesAndDerivativesAsGiven) {
  const MothModel moth = LoadMothModel(HOVERLAB_DATA_DIR "/moth/manduca_trimmed.json");
  const MassProperties mass = ComputeMassProperties(moth);
  AeroDerivatives d;
  d.D_F << 1, 2, 3, 4, 5, 6;
  d.D_M << 7, 8, 9;
  const ReducedModel model = MakeReducedModel(moth, mass, d);
  EXPECT_EQ(model.body_com_in_body_m, mass.body_com_in_body_m);
  EXPECT_EQ(model.wing_com_in_stroke_plane_m, mass.wing_pair_com_in_stroke_plane_m);
  EXPECT_EQ(model.wing_inertia_kg_m2, mass.wing_pair_pitch_inertia_kg_m2);
  EXPECT_EQ(model.D_F, d.D_F);
  EXPECT_EQ(model.D_M, d.D_M);
  EXPECT_DOUBLE_EQ(model.rate_gain_scale(),
                   moth.total_mass_kg * moth.gravity_m_s2 * moth.wing.length_m * moth.period_s);
}

}  // namespace
}  // namespace hoverlab
