#include "sim/flight/sweep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/constants.h"
#include "sim/flight/linearisation.h"
#include "sim/flight/map_agreement.h"
#include "tests/flight/default_moth.h"

namespace hoverlab {
namespace {


Perturbation<double> Tilt10() {
  Perturbation<double> p;
  p.initial_tilt_rad = 10 * kRadPerDeg;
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

TEST(SweepTest, SharesAreStridedAndCoverEveryCellOnce) {
  EXPECT_EQ(ShareCells(7, 0, 3), (std::vector<int>{0, 3, 6}));
  EXPECT_EQ(ShareCells(7, 2, 3), (std::vector<int>{2, 5}));
  EXPECT_TRUE(ShareCells(2, 2, 3).empty());  // more processes than cells
  std::vector<int> seen(23, 0);
  for (int s = 0; s < 4; ++s) {
    for (int k : ShareCells(23, s, 4)) ++seen[k];
  }
  EXPECT_EQ(seen, std::vector<int>(23, 1));
}

// What `mpirun -np 3 hoverlab sweep` does, without MPI: each share run alone, packed, and unpacked
// into one map, which must equal the map of one process bit for bit (the CSV is compared byte for
// byte in tests/app/sweep_mpi_test.cpp).
TEST(SweepTest, MergedSharesEqualTheWholeMap) {
  const ReducedModel model = testing::DefaultReducedModel();
  SweepOptions options = StudySweep(SweepVariables::kGains, 5);
  FlightRunOptions run;
  run.duration_wingbeats = 4;
  const ControllerSettings base{ControllerType::kNeurosensory, 0.2, 0.1, 0.1, 1};
  const SweepMap whole = RunSweep(model, base, Tilt10(), run, options);
  constexpr int kShares = 3;
  SweepMap merged;
  for (int s = 0; s < kShares; ++s) {
    options.share_index = s;
    options.share_count = kShares;
    int last_total = -1;
    const SweepMap share = RunSweep(model, base, Tilt10(), run, options, [&](int, int total) { last_total = total; });
    EXPECT_EQ(last_total, 2 * static_cast<int>(ShareCells(25, s, kShares).size()));  // its own cells, sims and roots
    EXPECT_TRUE(std::isnan(share.cells[(s + 1) % kShares].peak_tilt_rad));           // another share's: untouched
    const std::vector<double> packed = PackShareResults(share, s, kShares);
    ASSERT_EQ(packed.size(), ShareCells(25, s, kShares).size() * kSweepCellResults);
    if (s == 0) merged = share;
    UnpackShareResults(packed, s, kShares, &merged);
  }
  ASSERT_EQ(merged.cells.size(), whole.cells.size());
  int diverged = 0;
  for (std::size_t k = 0; k < whole.cells.size(); ++k) {
    const SweepCell &a = whole.cells[k], &b = merged.cells[k];
    EXPECT_EQ(a.controller.G_C_star, b.controller.G_C_star) << k;
    EXPECT_EQ(a.controller.G_V_star, b.controller.G_V_star) << k;
    EXPECT_EQ(a.peak_tilt_rad, b.peak_tilt_rad) << k;  // exact: the same computation, wherever it ran
    EXPECT_EQ(a.diverged, b.diverged) << k;
    EXPECT_EQ(a.growth_rate_per_s, b.growth_rate_per_s) << k;
    EXPECT_EQ(a.root_refined, b.root_refined) << k;
    diverged += a.diverged;
  }
  EXPECT_GT(diverged, 0);  // the map holds both verdicts, so a swapped cell would show
  EXPECT_LT(diverged, 25);
}

// The rule for "away from the boundary" is map_agreement.h's: |σ − ln(20°/10°)/D| ≥ 1/D.
// 20 × 20 cells over the study's ranges (its figures have 100 × 100): 390 of 400 gain cells and
// 332 of 400 latency cells are away from the boundary, and all of them agreed (2026-12-14). At
// 40 × 40 (at least 97 % agreed there too) the latency map cost 59 s of the sanitizer run and 5 s
// of the release one; at 20 × 20, 0.4 s in release.
void ExpectAgreement(SweepVariables vary) {
  const ReducedModel model = testing::DefaultReducedModel();
  const SweepOptions options = StudySweep(vary, 20);
  FlightRunOptions run;
  const SweepMap map = RunSweep(model, {ControllerType::kNeurosensory, 0.2, 0.1, 0.1, 1}, Tilt10(), run, options);
  AgreementOptions agreement_options;
  agreement_options.duration_s = run.duration_wingbeats * model.period_s;
  agreement_options.initial_tilt_rad = 10 * kRadPerDeg;
  const MapAgreement a = CompareWithRoots(map, agreement_options);
  EXPECT_EQ(a.cells, 400);
  EXPECT_GT(a.cells_away, 300);  // the rule leaves most of the map in
  EXPECT_GE(a.fraction_away(), 0.97) << a.agree_away << "/" << a.cells_away;
}

TEST(SweepTest, GainMapAgreesWithTheCharacteristicRoots) { ExpectAgreement(SweepVariables::kGains); }
TEST(SweepTest, LatencyMapAgreesWithTheCharacteristicRoots) { ExpectAgreement(SweepVariables::kLatencies); }

}  // namespace
}  // namespace hoverlab
