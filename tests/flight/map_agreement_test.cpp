#include "sim/flight/map_agreement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hoverlab {
namespace {

SweepCell Cell(double peak_deg, bool diverged, double growth) {
  SweepCell c;
  c.peak_tilt_rad = peak_deg * std::numbers::pi / 180;
  c.diverged = diverged;
  c.growth_rate_per_s = growth;
  return c;
}

TEST(MapAgreementTest, ComparesVerdictsAwayFromTheThresholdGrowthRate) {
  AgreementOptions options;
  options.duration_s = 0.8;
  options.initial_tilt_rad = 10 * std::numbers::pi / 180;
  SweepMap map;
  // σ_thr = ln(20/10)/0.8 = 0.866/s, band 1.25/s: "away" is σ ≤ −0.384 or σ ≥ 2.116.
  map.cells = {Cell(5, false, -2.0),   // stable, decaying: agree
               Cell(90, true, 5.0),    // diverged, growing: agree
               Cell(12, false, 0.5),   // slow growth the threshold calls stable: near the boundary
               Cell(15, false, 3.0),   // growing fast but below 20°: disagree
               Cell(25, false, -1.0),  // decaying but above 20°: disagree
               Cell(5, false, NAN)};   // no root: not counted
  const MapAgreement a = CompareWithRoots(map, options);
  EXPECT_NEAR(a.threshold_growth_rate_per_s, std::log(2.0) / 0.8, 1e-15);
  EXPECT_DOUBLE_EQ(a.band_per_s, 1.25);
  EXPECT_EQ(a.cells, 5);
  EXPECT_EQ(a.cells_away, 4);
  EXPECT_EQ(a.agree_away, 2);
  EXPECT_EQ(a.agree_all, 3);
  EXPECT_DOUBLE_EQ(a.fraction_away(), 0.5);
}

TEST(MapAgreementTest, WithoutAnInitialTiltTheThresholdGrowthRateIsZero) {
  SweepMap map;
  map.cells = {Cell(1, false, -2.0)};
  const MapAgreement a = CompareWithRoots(map, AgreementOptions{});
  EXPECT_EQ(a.threshold_growth_rate_per_s, 0.0);
  EXPECT_EQ(a.agree_away, 1);
}

}  // namespace
}  // namespace hoverlab
