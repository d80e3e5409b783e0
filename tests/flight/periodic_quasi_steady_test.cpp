// The periodic quasi-steady mode of the reduced model: instantaneous blade-element loads instead
// of the linearised cycle means (MODEL.md, "Quasi-steady, time-periodic").
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/constants.h"
#include "sim/flight/flight_run.h"
#include "sim/flight/scenario.h"
#include "tests/support/temp_dir.h"

namespace hoverlab {
namespace {


Scenario Hover(const std::string& aerodynamics, const std::string& controller) {
  testing::TempDir dir;
  const std::string data = HOVERLAB_DATA_DIR;
  const std::string path = dir.Write(
      "s.json", R"({"name": "hover", "model": ")" + data + R"(/moth/manduca_trimmed.json", "derivatives": ")" + data +
                    R"(/moth/derivatives_quasi_steady.json", "aerodynamics": ")" + aerodynamics +
                    R"(", "controller": {"type": ")" + controller +
                    R"("}, "perturbation": {"initial_tilt_deg": 0}, "duration_wingbeats": 4, "steps_per_wingbeat": 200})");
  return LoadScenario(path);
}

TEST(PeriodicQuasiSteadyTest, CycleMeanOfThePeriodicLoadsIsTheTrim) {
  // The model was trimmed with the same blade elements, so at rest the cycle mean of the periodic
  // loads is the equilibrium trim of MODEL.md, up to the trim's own 512-phase sampling (≈ 1 %).
  const Scenario scenario = Hover("quasi-steady", "idealised");
  const ReducedModel model = LoadScenarioModel(scenario);
  ASSERT_TRUE(static_cast<bool>(model.periodic_aero));
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  const int phases = 512;
  for (int k = 0; k < phases; ++k) mean += model.periodic_aero(model.period_s * k / phases, 0, 0, 0) / phases;
  const double weight = model.total_mass_kg() * model.gravity_m_s2;
  EXPECT_NEAR(mean.x(), model.trim_force_in_stroke_plane_N.x(), 0.01 * weight);
  EXPECT_NEAR(mean.y(), model.trim_force_in_stroke_plane_N.y(), 0.01 * weight);
  EXPECT_NEAR(mean.z(), model.trim_moment_Nm, 0.02 * std::abs(model.trim_moment_Nm));
}

TEST(PeriodicQuasiSteadyTest, TheWingbeatShakesTheBodyAndTheStepIsConverged) {
  // From rest the within-wingbeat forces swing the body (the linearised model would stay exactly
  // at the posture); 200 steps per wingbeat resolve the forcing: 400 change the pitch by < 0.1°.
  Scenario scenario = Hover("quasi-steady", "idealised");
  const ReducedModel model = LoadScenarioModel(scenario);
  const FlightRun run = RunFlight(model, scenario.controller, scenario.PerturbationInSi(model.period_s), scenario.RunOptions());
  ASSERT_FALSE(run.diverged);
  double lo = 1e9, hi = -1e9;
  for (const auto& s : run.samples) {
    lo = std::min(lo, s.body_pitch_rad);
    hi = std::max(hi, s.body_pitch_rad);
  }
  EXPECT_GT((hi - lo) * kDegPerRad, 0.5);
  scenario.steps_per_wingbeat = 400;
  const FlightRun fine = RunFlight(model, scenario.controller, scenario.PerturbationInSi(model.period_s), scenario.RunOptions());
  EXPECT_NEAR(fine.samples.back().body_pitch_rad * kDegPerRad, run.samples.back().body_pitch_rad * kDegPerRad, 0.1);
  const Scenario linear = Hover("linearised", "idealised");
  const FlightRun still = RunFlight(LoadScenarioModel(linear), linear.controller, linear.PerturbationInSi(model.period_s),
                                    linear.RunOptions());
  for (const auto& s : still.samples) EXPECT_NEAR(s.body_pitch_rad, model.body_pitch0_rad, 1e-9);
}

}  // namespace
}  // namespace hoverlab
