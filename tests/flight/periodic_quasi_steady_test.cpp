// The periodic quasi-steady mode of the reduced model: instantaneous blade-element loads instead
// of the linearised cycle means (MODEL.md, "Quasi-steady, time-periodic").
#include <gtest/gtest.h>

#include <Eigen/Geometry>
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

// The moth's centre of mass in the lab (MODEL.md: body at d_b in the body frame, wings at d_w in
// the stroke-plane frame, both from the hinge).
Eigen::Vector2d CentreOfMass(const ReducedModel& model, const FlightSample& f) {
  const Eigen::Rotation2Dd body(f.body_pitch_rad), stroke_plane(f.stroke_plane_rad);
  return Eigen::Vector2d(f.hinge_x_m, f.hinge_z_m) +
         (model.body_mass_kg * (body * model.body_com_in_body_m) +
          model.wing_mass_kg * (stroke_plane * model.wing_com_in_stroke_plane_m)) /
             model.total_mass_kg();
}

TEST(PeriodicQuasiSteadyTest, ReleasedAtTheZeroDriftVelocityTheMothDoesNotDriftAway) {
  // Released at rest at phase 0, the moth drifts at minus the wingbeat mean of its within-wingbeat
  // velocity oscillation; released at ZeroDriftReleaseVelocity its centre of mass stays. (The
  // hinge does not, in the first wingbeat: the body starts its pendulum swing about it.) v₀
  // leaves out the loads' response to the motion (X_u u …), which the run has: at rest the drift
  // is −v₀ to 15 %, released at v₀ it is below 5 % of |v₀|.
  Scenario scenario = Hover("quasi-steady", "idealised");
  const ReducedModel model = LoadScenarioModel(scenario);
  const Eigen::Vector2d v0 = ZeroDriftReleaseVelocity(model);
  ASSERT_GT(v0.norm(), 0.05);  // the oscillation is ≈ ±0.1 m/s (the CFD's moth: 0.12, 0.04 m/s)
  auto first_wingbeat_mean_velocity = [&](const Eigen::Vector2d& release) {
    Perturbation<double> perturbation = scenario.PerturbationInSi(model.period_s);
    perturbation.release_velocity_m_s = release;
    const FlightRun run = RunFlight(model, scenario.controller, perturbation, scenario.RunOptions());
    EXPECT_FALSE(run.diverged);
    EXPECT_NEAR(run.samples.front().u_m_s, (Eigen::Rotation2Dd(model.stroke_plane0_rad).inverse() * release).x(), 1e-15);
    const FlightSample& a = run.samples.front();
    const FlightSample& b = run.samples.at(scenario.steps_per_wingbeat);
    const Eigen::Vector2d mean = (CentreOfMass(model, b) - CentreOfMass(model, a)) / (b.time_s - a.time_s);
    return mean;
  };
  EXPECT_LT((first_wingbeat_mean_velocity(Eigen::Vector2d::Zero()) + v0).norm(), 0.15 * v0.norm());
  EXPECT_LT(first_wingbeat_mean_velocity(v0).norm(), 0.05 * v0.norm());
  // The linearised loads have no within-wingbeat oscillation to drift with.
  EXPECT_EQ(ZeroDriftReleaseVelocity(LoadScenarioModel(Hover("linearised", "idealised"))), Eigen::Vector2d::Zero());
}

}  // namespace
}  // namespace hoverlab
