#include "sim/flight/flight_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/constants.h"
#include "sim/flight/linearisation.h"
#include "tests/flight/default_moth.h"

namespace hoverlab {
namespace {


Perturbation<double> Tilt(double degrees) {
  Perturbation<double> p;
  p.initial_tilt_rad = degrees / kDegPerRad;
  return p;
}

TEST(FlightRunTest, DefaultMothIsUnstableOpenLoopAndStableWithTheIdealisedController) {
  const ReducedModel model = testing::DefaultReducedModel();
  FlightRunOptions options;
  const FlightRun open = RunFlight(model, {ControllerType::kOpenLoop}, Tilt(10), options);
  EXPECT_TRUE(open.diverged);
  EXPECT_GT(open.peak_tilt_rad * kDegPerRad, 90.0);  // past the cap, not clipped to it
  EXPECT_LT(open.diverged_at_s, 20 * model.period_s);
  const FlightRun ideal = RunFlight(model, {ControllerType::kIdealised}, Tilt(10), options);
  EXPECT_FALSE(ideal.diverged);
  EXPECT_EQ(ideal.peak_tilt_rad, 0.0);  // the stroke plane is held
  // The body swings like a pendulum below the hinge, within the initial tilt's reach.
  EXPECT_LT(ideal.peak_body_tilt_rad * kDegPerRad, 20.0);
  EXPECT_GT(ideal.peak_body_tilt_rad * kDegPerRad, 5.0);
  // The linearisations say the same, with margins far beyond the roots' round-off.
  EXPECT_GT(RightmostRoot(LinearisedClosedLoop(model, {ControllerType::kOpenLoop})).growth_rate_per_s(), 1.0);
  EXPECT_LT(RightmostRoot(LinearisedClosedLoop(model, {ControllerType::kIdealised})).growth_rate_per_s(), -0.1);
}

TEST(FlightRunTest, HalvingTheStepChangesTheStabilityMeasureByLessThanATenthOfADegree) {
  const ReducedModel model = testing::DefaultReducedModel();
  FlightRunOptions coarse, fine;
  coarse.record = fine.record = false;
  fine.steps_per_wingbeat = 2 * coarse.steps_per_wingbeat;
  // Case 1 and Case 2, and cells near the rate-gain and visual-gain boundaries of the gain map.
  const ControllerSettings cells[] = {
      {ControllerType::kNeurosensory, 0.2, 0.1, 0.1, 1.0},  {ControllerType::kNeurosensory, 0.25, 0.1, 0.1, 1.0},
      {ControllerType::kNeurosensory, 0.34, 0.2, 0.1, 1.0}, {ControllerType::kNeurosensory, 0.2, 0.33, 0.1, 1.0},
      {ControllerType::kNeurosensory, 0.2, 0.1, 0.17, 3.0}, {ControllerType::kIdealised}};
  for (const ControllerSettings& c : cells) {
    const FlightRun a = RunFlight(model, c, Tilt(10), coarse), b = RunFlight(model, c, Tilt(10), fine);
    ASSERT_FALSE(a.diverged || b.diverged) << c.G_C_star << " " << c.G_V_star;
    EXPECT_LT(std::abs(a.peak_tilt_rad - b.peak_tilt_rad) * kDegPerRad, 0.1);
    EXPECT_LT(std::abs(a.peak_body_tilt_rad - b.peak_body_tilt_rad) * kDegPerRad, 0.1);
  }
}

TEST(FlightRunTest, RecordsEveryNodeAndEveryWingbeat) {
  const ReducedModel model = testing::DefaultReducedModel();
  FlightRunOptions options;
  options.duration_wingbeats = 4;
  options.steps_per_wingbeat = 20;
  const FlightRun run = RunFlight(model, {ControllerType::kNeurosensory, 0.2, 0.1, 0.1, 1.0}, Tilt(3), options);
  ASSERT_EQ(run.samples.size(), 81u);
  EXPECT_EQ(run.steps, 80);
  EXPECT_EQ(run.stroke_plane_means_rad.size(), 4u);
  EXPECT_DOUBLE_EQ(run.samples.back().time_s, 4 * model.period_s);
  EXPECT_DOUBLE_EQ(run.samples.front().body_pitch_rad, model.body_pitch0_rad + 3 / kDegPerRad);
  EXPECT_FALSE(run.diverged);
  EXPECT_TRUE(std::isnan(run.diverged_at_s));
}

TEST(FlightRunTest, APulseAloneMovesTheMothFromRest) {
  const ReducedModel model = testing::DefaultReducedModel();
  Perturbation<double> pulse;
  pulse.pulse_moment_Nm = 3e-5;
  pulse.pulse_onset_s = model.period_s;
  pulse.pulse_width_s = model.period_s;
  FlightRunOptions options;
  options.duration_wingbeats = 3;
  const FlightRun run = RunFlight(model, {ControllerType::kIdealised}, pulse, options);
  // Untouched before the onset (to the trim's round-off), pitched nose-up after it.
  EXPECT_NEAR(run.samples[50].body_pitch_rad, model.body_pitch0_rad, 1e-12);
  EXPECT_GT(run.samples.back().body_pitch_rad - model.body_pitch0_rad, 1e-3);
}

}  // namespace
}  // namespace hoverlab
