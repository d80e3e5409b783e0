#include "sim/flight/quasi_steady.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/constants.h"

namespace hoverlab {
namespace {


const MothModel& Model() {
  static const MothModel model = LoadMothModel(std::string(HOVERLAB_DATA_DIR) + "/moth/manduca.json");
  return model;
}

TEST(QuasiSteadyTest, CoefficientsAreTheDickinson1999FitsInDegrees) {
  // Values of the published fits, worked by hand (α in degrees; radians would give nonsense).
  EXPECT_NEAR(LiftCoefficientDickinson1999(0), 0.0269, 1e-4);
  EXPECT_NEAR(LiftCoefficientDickinson1999(45), 1.8046, 1e-4);
  EXPECT_NEAR(LiftCoefficientDickinson1999(90), 0.1011, 1e-4);
  EXPECT_NEAR(DragCoefficientDickinson1999(0), 0.3927, 1e-4);
  EXPECT_NEAR(DragCoefficientDickinson1999(45), 1.7037, 1e-4);
  EXPECT_NEAR(DragCoefficientDickinson1999(90), 3.4609, 1e-4);
  EXPECT_NEAR(RotationalCoefficientSaneDickinson2002(0.25), std::numbers::pi / 2, 1e-15);
}

// A wing revolving at constant rate Ω at fixed α, the experiment behind the coefficients.
TEST(QuasiSteadyTest, ASteadilyRevolvingWingReturnsTheCoefficients) {
  const double omega = 30.0;  // rad/s
  QuasiSteadyOptions options;
  double sum_c_r2 = 0;
  const double dr = Model().wing.length_m / options.strips;
  for (int i = 0; i < options.strips; ++i) {
    const double r = (i + 0.5) * dr;
    sum_c_r2 += Model().wing.mean_chord_m * Model().wing.planform.ChordOverMean(r / Model().wing.length_m) * r * r * dr;
  }
  const double q = 0.5 * Model().air_density_kg_m3 * omega * omega * sum_c_r2;
  for (double alpha_deg : {10.0, 30.0, 45.0, 70.0}) {
    const PoseFunction revolve = [&](double t) { return WingPose{omega * t, 0.0, alpha_deg * kRadPerDeg}; };
    const WingLoads loads = WingLoadsAt(Model(), revolve, 0.0, BodyMotion{}, +1, options);
    // At φ = 0 the wing moves along +x_s: lift is +z_s, drag −x_s. Rotational and added-mass
    // terms vanish for a steady revolution, so all terms on must still give the fits.
    EXPECT_NEAR(loads.force_N.z() / q, LiftCoefficientDickinson1999(alpha_deg), 1e-6) << alpha_deg;
    EXPECT_NEAR(-loads.force_N.x() / q, DragCoefficientDickinson1999(alpha_deg), 1e-6) << alpha_deg;
  }
}

TEST(QuasiSteadyTest, SymmetricWingsGiveNoSideForceRollOrYaw) {
  for (int k = 0; k < 16; ++k) {
    const WingLoads loads = PairLoadsAt(Model(), Model().period_s * k / 16.0, BodyMotion{0.1, -0.05, 0.3});
    const double scale = loads.force_N.norm();
    EXPECT_NEAR(loads.force_N.y(), 0.0, 1e-12 * scale);
    EXPECT_NEAR(loads.moment_Nm.x(), 0.0, 1e-12 * scale * Model().wing.length_m);
    EXPECT_NEAR(loads.moment_Nm.z(), 0.0, 1e-12 * scale * Model().wing.length_m);
  }
}

TEST(QuasiSteadyTest, AddedMassOfAHeavingPlate) {
  // Wing out sideways (φ = 0), chord along x_s (θ_f = 0), elevation oscillating: the plate heaves
  // along its normal with a_n = −r ψ̈, and F_z = −Σ ρ (π/4) c² r ψ̈ cos ψ dr.
  const double amplitude = 0.2, omega = 2 * std::numbers::pi * 25, t = 0.003;
  const PoseFunction heave = [&](double time) { return WingPose{0.0, amplitude * std::sin(omega * time), 0.0}; };
  QuasiSteadyOptions options;
  options.translational = options.rotational = false;
  const WingLoads loads = WingLoadsAt(Model(), heave, t, BodyMotion{}, +1, options);
  const double psi = amplitude * std::sin(omega * t), psi_dd = -amplitude * omega * omega * std::sin(omega * t);
  double expected = 0;
  const double dr = Model().wing.length_m / options.strips;
  for (int i = 0; i < options.strips; ++i) {
    const double r = (i + 0.5) * dr;
    const double c = Model().wing.mean_chord_m * Model().wing.planform.ChordOverMean(r / Model().wing.length_m);
    expected -= Model().air_density_kg_m3 * std::numbers::pi / 4 * c * c * r * psi_dd * std::cos(psi) * dr;
  }
  EXPECT_NEAR(loads.force_N.z() / expected, 1.0, 1e-5);
}

TEST(QuasiSteadyTest, PitchingUpWhileTranslatingAddsLift) {
  const double omega = 30.0;
  auto lift = [&](double pitch_rate) {
    const PoseFunction pose = [&](double t) { return WingPose{omega * t, 0.0, 40 * kRadPerDeg + pitch_rate * t}; };
    QuasiSteadyOptions options;
    options.added_mass = false;
    return WingLoadsAt(Model(), pose, 0.0, BodyMotion{}, +1, options).force_N.z();
  };
  EXPECT_GT(lift(20.0), lift(0.0));
  EXPECT_LT(lift(-20.0), lift(0.0));
}

TEST(QuasiSteadyTest, ForwardFlightVelocityEntersTheElementVelocity) {
  // Mid-downstroke the wings move along +x_s: moving the hinge along +x_s too makes them meet the
  // air faster (more force), moving it backwards slower (less).
  const double t = 0.25 * Model().period_s;
  const double at_rest = PairLoadsAt(Model(), t, BodyMotion{}).force_N.norm();
  EXPECT_GT(PairLoadsAt(Model(), t, BodyMotion{0.5, 0, 0}).force_N.norm(), at_rest);
  EXPECT_LT(PairLoadsAt(Model(), t, BodyMotion{-0.5, 0, 0}).force_N.norm(), at_rest);
}

}  // namespace
}  // namespace hoverlab
