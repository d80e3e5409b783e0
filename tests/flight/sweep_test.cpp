#include "sim/flight/sweep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/flight/linearisation.h"
#include "sim/flight/map_agreement.h"
#include "tests/flight/default_moth.h"

namespace hoverlab {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

Perturbation<double> Tilt10() {
  Perturbation<double> p;
  p.initial_tilt_rad = 10 * kDeg;
  return p;
}

TEST(SweepTest, GridCoversTheStudysRangesAndKeepsTheOtherParameters) {
  const ReducedModel model = testing::DefaultReducedModel();
  SweepOptions options = StudySweep(SweepVariables::kLatencies, 3);
  options.roots = false;
  FlightRunOptions run;
  run.duration_wingbeats = 2;
  int calls = 0, last = 0;
  const SweepMap map = RunSweep(model, {ControllerType::kNeurosensory, 0.2, 0.1, 0.1, 1}, Tilt10(), run, options,
                                [&](int done, int total) {
                                  ++calls;
                                  last = done;
                                  EXPECT_EQ(total, 9);
                                });
  EXPECT_EQ(map.x, (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(map.y, (std::vector<double>{0, 10, 20}));
  EXPECT_EQ(map.at(2, 1).controller.t_C_star, 1.0);
  EXPECT_EQ(map.at(2, 1).controller.t_V_star, 10.0);
  EXPECT_EQ(map.at(2, 1).controller.G_C_star, 0.2);
  EXPECT_EQ(map.at(2, 1).controller.G_V_star, 0.1);
  EXPECT_TRUE(std::isnan(map.at(0, 0).growth_rate_per_s));
  EXPECT_GE(calls, 1);
  EXPECT_EQ(last, 9);
}

TEST(SweepTest, EachCellIsTheRunOfItsController) {
  const ReducedModel model = testing::DefaultReducedModel();
  SweepOptions options = StudySweep(SweepVariables::kGains, 4);
  FlightRunOptions run;
  const SweepMap map = RunSweep(model, {ControllerType::kNeurosensory, 0.2, 0.1, 0.1, 1}, Tilt10(), run, options);
  for (int k : {0, 5, 15}) {
    const SweepCell& cell = map.cells[k];
    const FlightRun alone = RunFlight(model, cell.controller, Tilt10(), run);
    EXPECT_EQ(cell.peak_tilt_rad, alone.peak_tilt_rad);
    EXPECT_EQ(cell.diverged, alone.diverged);
    EXPECT_EQ(cell.growth_rate_per_s, RightmostRoot(LinearisedClosedLoop(model, cell.controller)).growth_rate_per_s());
  }
}

// The rule for "away from the boundary" is map_agreement.h's: |σ − ln(20°/10°)/D| ≥ 1/D.
void ExpectAgreement(SweepVariables vary) {
  const ReducedModel model = testing::DefaultReducedModel();
  const SweepOptions options = StudySweep(vary, 40);
  FlightRunOptions run;
  const SweepMap map = RunSweep(model, {ControllerType::kNeurosensory, 0.2, 0.1, 0.1, 1}, Tilt10(), run, options);
  AgreementOptions agreement_options;
  agreement_options.duration_s = run.duration_wingbeats * model.period_s;
  agreement_options.initial_tilt_rad = 10 * kDeg;
  const MapAgreement a = CompareWithRoots(map, agreement_options);
  EXPECT_EQ(a.cells, 1600);
  EXPECT_GT(a.cells_away, 1200);  // the rule leaves most of the map in
  EXPECT_GE(a.fraction_away(), 0.97) << a.agree_away << "/" << a.cells_away;
}

TEST(SweepTest, GainMapAgreesWithTheCharacteristicRoots) { ExpectAgreement(SweepVariables::kGains); }
TEST(SweepTest, LatencyMapAgreesWithTheCharacteristicRoots) { ExpectAgreement(SweepVariables::kLatencies); }

}  // namespace
}  // namespace hoverlab
